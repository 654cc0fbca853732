#include "filter/statistical_outliers.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "noise/gaussian_noise.h"
#include "noise/outliers.h"

using namespace dfnf;

TEST_CASE("statistical outliers: displaced points are flagged, surface points are not", "[filter]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_cube(), {10000, 2});
  Points points = add_gaussian_noise(s.points, 0.005, 3);
  const std::vector<uint8_t> moved = add_outliers(points, 0.03, 1.0, 4);
  const std::vector<uint8_t> flagged = flag_statistical_outliers(points);
  size_t caught = 0, moved_count = 0, false_alarms = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    moved_count += moved[i];
    caught += moved[i] && flagged[i];
    false_alarms += !moved[i] && flagged[i];
  }
  // Some displaced points land near the surface again and are rightly not outliers.
  CHECK(caught > 0.7 * moved_count);
  CHECK(false_alarms < 0.005 * points.size());
  REQUIRE_THROWS_AS(flag_statistical_outliers(Points(5, Vec3::Zero())), Error);
}

