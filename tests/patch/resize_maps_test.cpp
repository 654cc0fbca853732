#include "patch/resize_maps.h"

#include <catch2/catch.hpp>

using namespace dfnf;

TEST_CASE("48 to 32 bilinear resize keeps constants and linear ramps", "[patch]") {
  std::vector<float> maps(2 * 48 * 48);
  for (int r = 0; r < 48; ++r)
    for (int c = 0; c < 48; ++c) {
      maps[r * 48 + c] = 0.25f;           // constant
      maps[2304 + r * 48 + c] = float(c);  // ramp in columns
    }
  const std::vector<float> out = resize_maps(maps, 48, 32);
  REQUIRE(out.size() == 2 * 32 * 32);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c) {
      CHECK(out[r * 32 + c] == Approx(0.25f));
      // Half-pixel centres: output column c samples input column 1.5c + 0.25.
      CHECK(out[1024 + r * 32 + c] == Approx(1.5 * c + 0.25));
    }
}
