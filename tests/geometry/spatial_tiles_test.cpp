#include "geometry/spatial_tiles.h"

#include <catch2/catch.hpp>
#include <random>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("tiles: each point is core once, and the halo holds every point within reach of a core point", "[geometry]") {
  const Points cloud = sample_mesh_by_area(test::make_cube(), {3000, 4}).points;
  TileParams params;
  params.max_points = 400;
  params.halo = 0.15;
  const std::vector<Tile> tiles = make_tiles(cloud, params);
  REQUIRE(tiles.size() == 8);  // 3000 → 1500 → 750 → 375
  std::vector<int> owners(cloud.size(), 0);
  for (const Tile& tile : tiles) {
    CHECK(tile.core.size() <= params.max_points);
    CHECK(std::is_sorted(tile.core.begin(), tile.core.end()));
    CHECK(std::is_sorted(tile.halo.begin(), tile.halo.end()));
    for (const size_t i : tile.core) {
      ++owners[i];
      CHECK(squared_distance_to_box(cloud[i], tile.lower, tile.upper) == 0);
    }
    // Brute force: a point within the halo's width of some core point is core or halo.
    std::vector<uint8_t> in_tile(cloud.size(), 0);
    for (const size_t i : tile.core) in_tile[i] = 1;
    for (const size_t i : tile.halo) {
      CHECK_FALSE(in_tile[i]);
      in_tile[i] = 2;
    }
    size_t needed = 0;
    for (size_t j = 0; j < cloud.size(); ++j) {
      if (in_tile[j]) continue;
      for (const size_t i : tile.core)
        if ((cloud[j] - cloud[i]).norm() <= params.halo) {
          ++needed;
          break;
        }
    }
    CHECK(needed == 0);
    CHECK(tile.halo.size() > 0);
  }
  for (const int owner : owners) REQUIRE(owner == 1);
}

TEST_CASE("tiles: one tile when the cloud fits, and bad parameters are errors", "[geometry][errors]") {
  const Points cloud = sample_mesh_by_area(test::make_cube(), {500, 4}).points;
  const std::vector<Tile> one = make_tiles(cloud, {1000, 0.1});
  REQUIRE(one.size() == 1);
  CHECK(one[0].core.size() == cloud.size());
  CHECK(one[0].halo.empty());
  const Points same(50, Vec3(1, 2, 3));
  CHECK(make_tiles(same, {10, 0.0}).size() == 1);  // coincident points cannot be split
  REQUIRE_THROWS_WITH(make_tiles(Points{}, {}), Contains("empty"));
  REQUIRE_THROWS_WITH(make_tiles(cloud, {0, 0.1}), Contains("max_points"));
  REQUIRE_THROWS_WITH(make_tiles(cloud, {100, -1}), Contains("halo"));
  REQUIRE_THROWS_WITH(make_tiles(cloud, {100, std::nan("")}), Contains("halo"));
}
