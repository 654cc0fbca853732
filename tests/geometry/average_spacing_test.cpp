#include "geometry/average_spacing.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "geometry/kd_tree.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("r_avg of a regular grid is the mean distance to the 6 nearest neighbours", "[geometry]") {
  // Interior points of a unit grid: 4 neighbours at 1 and 2 at √2 (ties broken either way,
  // the 4 diagonal ones are at √2) → (4 + 2√2)/6.
  Points grid;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) grid.emplace_back(i, j, 0);
  const KdTree tree(grid);
  const double expected_interior = (4 + 2 * std::sqrt(2.0)) / 6;
  const double r_avg = compute_average_spacing(grid, tree);
  CHECK(r_avg == Approx(expected_interior).epsilon(0.03));  // the border pulls it up slightly
  CHECK(r_avg >= expected_interior);
  for (int threads : {1, 2, 3}) CHECK(compute_average_spacing(grid, tree, {6, threads}) == r_avg);
}

TEST_CASE("r_avg needs more points than neighbours", "[geometry][errors]") {
  Points few = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const KdTree tree(few);
  REQUIRE_THROWS_WITH(compute_average_spacing(few, tree), Contains("3 points"));
}

TEST_CASE("r_avg ignores a small far cluster much denser than the cloud, and scattered outliers", "[geometry]") {
  Points grid;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) grid.emplace_back(i, j, 0);
  const double alone = compute_average_spacing(grid);
  Points with_cluster = grid;
  for (int i = 0; i < 100; ++i) with_cluster.emplace_back(1000 + 1e-3 * (i % 10), 1e-3 * (i / 10), 0);
  CHECK(compute_average_spacing(with_cluster) == Approx(alone).epsilon(1e-12));
  AverageSpacingParams plain_mean;
  plain_mean.band = 1e300;
  CHECK(compute_average_spacing(with_cluster, plain_mean) < 0.975 * alone);  // 100 of 3,700 points near 0
  Points with_outliers = grid;
  for (int i = 0; i < 20; ++i) with_outliers.emplace_back(0, 0, 100 * (i + 1));
  CHECK(compute_average_spacing(with_outliers) == Approx(alone).epsilon(1e-12));
  AverageSpacingParams no_band;
  no_band.band = 0.5;
  REQUIRE_THROWS_WITH(compute_average_spacing(grid, no_band), Contains("band"));
}
