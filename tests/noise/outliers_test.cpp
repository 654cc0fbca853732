#include "noise/outliers.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;

TEST_CASE("outliers move the requested share of points, within the radius, reproducibly", "[noise]") {
  const Points clean(1000, Vec3(1, 2, 3));
  Points a = clean, b = clean;
  const auto mask = add_outliers(a, 0.06, 0.5, 7);
  add_outliers(b, 0.06, 0.5, 7);
  size_t moved = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK((a[i] - clean[i]).norm() <= 0.5);
    CHECK(static_cast<bool>(mask[i]) == (a[i] != clean[i]));
    moved += mask[i];
  }
  CHECK(moved == 60);
  CHECK(a == b);
  REQUIRE_THROWS_AS(add_outliers(a, 1.5, 0.1, 1), Error);
  REQUIRE_THROWS_AS(add_outliers(a, 0.1, -1, 1), Error);
}
