#include "io/triangulate_polygon.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dfnf;

namespace {
// Sum of the unsigned areas: equals the polygon's area only when the triangles tile it.
double total_area(const std::vector<std::array<int, 3>>& triangles, const Points& v) {
  double area = 0;
  for (const auto& t : triangles) area += 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
  return area;
}
// A concave star 10-gon in the plane z = x + 2y (tilted, so the projection matters).
Points star(int spikes = 5) {
  Points v;
  for (int i = 0; i < 2 * spikes; ++i) {
    const double a = M_PI * i / spikes, r = i % 2 ? 0.4 : 1.0;
    const double x = r * std::cos(a), y = r * std::sin(a);
    v.emplace_back(x, y, x + 2 * y);
  }
  return v;
}
std::vector<long> iota(size_t n) {
  std::vector<long> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = static_cast<long>(i);
  return p;
}
}  // namespace

TEST_CASE("a convex polygon gives the fan from its first vertex", "[io][mesh]") {
  const Points v{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const auto t = triangulate_polygon(iota(4), v);
  REQUIRE(t.size() == 2);
  CHECK(t[0] == std::array<int, 3>{0, 1, 2});
  CHECK(t[1] == std::array<int, 3>{0, 2, 3});
}

TEST_CASE("a concave star is tiled exactly, with the polygon's winding", "[io][mesh]") {
  const Points v = star();
  const auto t = triangulate_polygon(iota(v.size()), v);
  REQUIRE(t.size() == v.size() - 2);
  // Area of the star in its plane: 10 triangles centre-outer-inner, scaled by |(−1, −2, 1)|.
  const double planar = 10 * 0.5 * 1.0 * 0.4 * std::sin(M_PI / 5), scale = std::sqrt(6.0);
  CHECK(total_area(t, v) == Approx(planar * scale).epsilon(1e-12));
  // The fan from vertex 0 overlaps itself and leaves the face: its area sum is larger.
  std::vector<std::array<int, 3>> fan;
  for (int k = 1; k + 1 < 10; ++k) fan.push_back({0, k, k + 1});
  CHECK(total_area(fan, v) > 1.2 * planar * scale);
  // Same winding as the polygon: every triangle's normal points along Newell's (−1, −2, 1).
  for (const auto& f : t) CHECK((v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).dot(Vec3(-1, -2, 1)) > 0);
}

TEST_CASE("a degenerate polygon still gives n - 2 triangles", "[io][mesh][errors]") {
  const Points v{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  CHECK(triangulate_polygon(iota(4), v).size() == 2);
}
