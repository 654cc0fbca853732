#include "geometry/kd_tree.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace dfnf;

TEST_CASE("kd-tree answers do not depend on the tree's shape, ties included", "[geometry]") {
  // A grid: every point has many neighbours at exactly the same distance. A tree over a subset
  // (indexed in the same order) must give the subset's points the whole tree's answers.
  Points grid, left;
  std::vector<size_t> left_to_grid;
  for (int a = 0; a < 30; ++a)
    for (int b = 0; b < 30; ++b) {
      grid.emplace_back(a, b, 0);
      if (a < 16) {
        left.emplace_back(a, b, 0);
        left_to_grid.push_back(grid.size() - 1);
      }
    }
  const KdTree whole(grid), part(left);
  std::vector<Neighbor> from_whole, from_part;
  size_t compared = 0;
  for (size_t i = 0; i < left.size(); ++i) {
    if (left[i].x() > 12) continue;  // its neighbourhoods lie within the subset
    for (const size_t k : {4, 5, 9, 13}) {
      whole.knn_search(left[i], k, from_whole);
      part.knn_search(left[i], k, from_part);
      REQUIRE(from_part.size() == from_whole.size());
      for (size_t j = 0; j < from_part.size(); ++j) {
        CHECK(left_to_grid[from_part[j].first] == from_whole[j].first);
        CHECK(from_part[j].second == from_whole[j].second);
      }
      ++compared;
    }
    whole.radius_search(left[i], 2.5, from_whole);
    part.radius_search(left[i], 2.5, from_part);
    REQUIRE(from_part.size() == from_whole.size());
    for (size_t j = 0; j < from_part.size(); ++j) CHECK(left_to_grid[from_part[j].first] == from_whole[j].first);
    for (size_t j = 1; j < from_whole.size(); ++j) CHECK(from_whole[j - 1].first < from_whole[j].first);
  }
  CHECK(compared > 1000);
}
