#include "data/patch_augment.h"

#include <catch2/catch.hpp>

#include "noise/gaussian_noise.h"

using namespace dfnf;

namespace {
// The height map of the plane through the patch centre with normal n, in units of r:
// h = −(n_x x + n_y y)/n_z at each cell centre (x: columns, y: rows).
std::vector<float> plane_map(const Vec3& n, int m) {
  std::vector<float> map(m * m);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < m; ++c) {
      const double x = (c + 0.5) / m * 2 - 1, y = (r + 0.5) / m * 2 - 1;
      map[r * m + c] = static_cast<float>(-(n.x() * x + n.y() * y) / n.z());
    }
  return map;
}
}  // namespace

TEST_CASE("frame augmentations move maps and labels consistently", "[data]") {
  const int m = 48;
  Vec3 n(0.3, -0.5, 0.8);
  n.normalize();
  const std::vector<float> original = plane_map(n, m);
  for (int bits = 0; bits < 16; ++bits) {
    FrameAugmentation a{bool(bits & 1), bool(bits & 2), bool(bits & 4), bool(bits & 8)};
    std::vector<float> map = original;
    augment_map(a, map.data(), m);
    const Vec3 label = augment_label(a, n);
    CHECK(label.z() >= 0);
    // The augmented map is the map of the plane whose normal is the augmented label.
    const std::vector<float> expected = plane_map(label, m);
    double worst = 0;
    for (int k = 0; k < m * m; ++k) worst = std::max(worst, double(std::abs(map[k] - expected[k])));
    INFO("augmentation bits " << bits);
    CHECK(worst < 1e-5);
  }
}

TEST_CASE("augmentation draws are seeded and respect the switches", "[data]") {
  int swaps = 0;
  for (uint64_t s = 0; s < 200; ++s) {
    const FrameAugmentation a = draw_frame_augmentation(s, true, false);
    swaps += a.swap;
    CHECK_FALSE(a.flip_x);
    CHECK_FALSE(a.flip_z);
    const FrameAugmentation b = draw_frame_augmentation(s, true, true);
    CHECK(b.swap == draw_frame_augmentation(s, true, true).swap);
  }
  CHECK(swaps > 60);
  CHECK(swaps < 140);
}
