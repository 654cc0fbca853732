#include "render/canvas.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

// The pixels of `text` drawn alone, black on white, as 0/1 ink (any channel below 200).
std::vector<int> ink_of(const std::string& text, int scale = 2) {
  Canvas canvas(120, 40);
  canvas.text(4, 4, text, {0, 0, 0}, scale);
  std::vector<int> ink;
  for (int y = 0; y < canvas.height(); ++y)
    for (int x = 0; x < canvas.width(); ++x) ink.push_back(canvas.get(x, y).r < 200);
  return ink;
}

int count(const std::vector<int>& ink) {
  int n = 0;
  for (int v : ink) n += v;
  return n;
}

}  // namespace

TEST_CASE("text is drawn from a real font: g is not 9, widths are proportional, Unicode draws", "[render]") {
  const std::vector<int> g = ink_of("g"), nine = ink_of("9");
  CHECK(count(g) > 20);
  CHECK(count(nine) > 20);
  CHECK(g != nine);
  CHECK(Canvas::text_width("iiii") < Canvas::text_width("WWWW"));
  CHECK(Canvas::text_width("ab", 2) > Canvas::text_width("ab", 1));
  // Characters beyond ASCII, as the labels use them, leave ink where the 5×7 font had none.
  CHECK(count(ink_of("σ")) > 10);
  CHECK(count(ink_of("×°")) > 10);
  Canvas canvas(60, 20);
  CHECK(canvas.text(2, 2, "10°", {0, 0, 0}) == Canvas::text_width("10°"));
}

TEST_CASE("text that is not UTF-8 is an error", "[render][errors]") {
  Canvas canvas(40, 20);
  REQUIRE_THROWS_WITH(canvas.text(0, 0, "a\xff", {0, 0, 0}), Contains("not UTF-8"));
  REQUIRE_THROWS_WITH(Canvas::text_width("\xce"), Contains("not UTF-8"));  // a sequence cut short
}
