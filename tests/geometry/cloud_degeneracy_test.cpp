#include "geometry/cloud_degeneracy.h"

#include <catch2/catch.hpp>

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
Points grid(double tilt_z) {
  Points p;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) p.emplace_back(i, j, tilt_z * (i + j) + 1e6);  // far from the origin
  return p;
}
}  // namespace

TEST_CASE("a plane, a line and a point are told apart from a volume", "[geometry]") {
  CHECK(detect_degeneracy(grid(0.5)) == Degeneracy::Coplanar);
  Points line;
  for (int i = 0; i < 50; ++i) line.emplace_back(1 + 2.0 * i, 3 - 1.0 * i, 0.5 * i);
  CHECK(detect_degeneracy(line) == Degeneracy::Collinear);
  CHECK(detect_degeneracy(Points(7, Vec3(1, 2, 3))) == Degeneracy::Coincident);
  Points volume = grid(0);
  volume.emplace_back(0, 0, 1e6 + 1);
  CHECK(detect_degeneracy(volume) == Degeneracy::None);
  CHECK(degeneracy_warning(Degeneracy::None, "c.xyz", 3).empty());
  CHECK_THAT(degeneracy_warning(Degeneracy::Collinear, "c.xyz", 50), Contains("c.xyz") && Contains("one line"));
  CHECK_THAT(degeneracy_warning(Degeneracy::Coplanar, "c.xyz", 100), Contains("one plane"));
}

TEST_CASE("a coplanar cloud's plane normal is exact", "[geometry]") {
  const Vec3 n = plane_normal(grid(0.5));  // z = 0.5 (x + y) + c: normal ∝ (−0.5, −0.5, 1)
  const Vec3 expected = Vec3(-0.5, -0.5, 1).normalized();
  CHECK(std::abs(n.dot(expected)) == Approx(1.0).epsilon(1e-12));
  CHECK(n.norm() == Approx(1.0));
}
