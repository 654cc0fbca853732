#include "patch/patch_frame_labels.h"

#include <catch2/catch.hpp>

#include "noise/gaussian_noise.h"

using namespace dfnf;

TEST_CASE("eigen-space labels round-trip to the world normal up to sign", "[patch]") {
  const Mat3 E = random_rotation(21);
  for (uint64_t s = 0; s < 20; ++s) {
    const Vec3 n = random_rotation(100 + s).col(0);
    const Vec3 local = normal_to_patch_label(E, n);
    CHECK(local.z() >= 0);
    CHECK(local.norm() == Approx(1.0));
    const Vec3 back = patch_output_to_normal(E, local);
    CHECK(std::abs(back.dot(n)) == Approx(1.0));
    // Both orientations of an unoriented normal give the same label.
    CHECK((normal_to_patch_label(E, -n) - local).norm() < 1e-12);
  }
  const auto six = normals_to_patch_label(E, Vec3::UnitX(), -Vec3::UnitY());
  CHECK(six(2) >= 0);
  CHECK(six(5) >= 0);
}
