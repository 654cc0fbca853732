#include "ground_truth/virtual_scan.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("a virtual scan keeps what its viewpoints see, facing them, and adds noise along the line of sight", "[ground_truth]") {
  const TriangleMesh sphere = test::make_icosphere(3, 1.0);
  VirtualScanParams params;
  params.samples = 4000;
  params.viewpoints = 1;
  params.max_incidence_deg = 60;
  params.range_noise = 0.01;
  const VirtualScan scan = virtual_scan(sphere, params);
  REQUIRE(scan.viewpoints.size() == 1);
  const Vec3 eye = scan.viewpoints[0];
  CHECK(eye.norm() == Approx(1.5 * std::sqrt(12.0)).epsilon(0.02));  // 1.5 diagonals from the centre
  // One viewpoint sees the cap of incidence ≤ 60°: near (1 − cos 60°)/2 = 25 % of the sphere's area
  // for a far viewpoint, somewhat less from 2.6 radii away.
  const double kept = static_cast<double>(scan.clean.size()) / params.samples;
  CHECK(kept > 0.12);
  CHECK(kept < 0.26);
  for (size_t i = 0; i < scan.clean.size(); ++i) {
    const Vec3 sight = scan.clean[i] - eye;
    CHECK(std::abs(scan.normals[i].dot(sight.normalized())) >= std::cos(60 * M_PI / 180) - 1e-12);
    CHECK(scan.clean[i].dot(eye) > 0);  // the near side only
    const Vec3 moved = scan.noisy[i] - scan.clean[i];
    CHECK(moved.cross(sight.normalized()).norm() < 1e-9 * (1 + moved.norm()));  // along the line of sight
  }
}

TEST_CASE("a virtual scan drops what a nearer part of the mesh hides", "[ground_truth]") {
  // A small square in front of a large one (z = 0.5 and z = 0), seen from above.
  TriangleMesh two;
  const auto square = [&](double half, double z) {
    const int base = static_cast<int>(two.vertices.size());
    two.vertices.insert(two.vertices.end(), {Vec3(-half, -half, z), Vec3(half, -half, z), Vec3(half, half, z), Vec3(-half, half, z)});
    two.faces.push_back({base, base + 1, base + 2});
    two.faces.push_back({base, base + 2, base + 3});
  };
  square(1.0, 0.0);
  square(0.3, 0.5);
  VirtualScanParams params;
  params.samples = 6000;
  params.viewpoints = 1;  // the first lattice direction is +z
  params.range_noise = 0;
  const VirtualScan scan = virtual_scan(two, params);
  const Vec3 eye = scan.viewpoints[0];
  REQUIRE(eye.z() > 1);
  size_t behind = 0, front = 0;
  for (const Vec3& p : scan.clean) {
    if (p.z() > 0.25) {
      ++front;
      continue;
    }
    // A point of the large square is hidden when the segment to the eye crosses the small one.
    const double t = (0.5 - p.z()) / (eye.z() - p.z());
    const Vec3 crossing = p + t * (eye - p);
    if (std::abs(crossing.x()) < 0.3 - 1e-9 && std::abs(crossing.y()) < 0.3 - 1e-9) ++behind;
  }
  CHECK(front > 100);
  CHECK(behind == 0);
  CHECK(scan.noisy == scan.clean);  // no noise asked
  REQUIRE_THROWS_WITH(virtual_scan(two, {100, 0}), Contains("viewpoints"));
  VirtualScanParams inside = params;
  inside.distance = 0.4;
  REQUIRE_THROWS_WITH(virtual_scan(two, inside), Contains("distance"));
}
