#include "io/triangulate_polygon.h"

#include <Eigen/Core>

#include <cmath>

namespace dfnf {

namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// True when `p` lies in the closed triangle abc of orientation `sign`.
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, double sign) {
  return sign * cross(a, b, p) >= 0 && sign * cross(b, c, p) >= 0 && sign * cross(c, a, p) >= 0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<long>& polygon, const Points& vertices) {
  const size_t n = polygon.size();
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(n >= 2 ? n - 2 : 0);
  auto emit = [&](size_t a, size_t b, size_t c) {
    triangles.push_back({static_cast<int>(polygon[a]), static_cast<int>(polygon[b]), static_cast<int>(polygon[c])});
  };
  if (n == 3) {
    emit(0, 1, 2);
    return triangles;
  }
  // Newell's normal: robust for concave and slightly non-planar polygons.
  Vec3 normal = Vec3::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = vertices[polygon[i]];
    const Vec3& q = vertices[polygon[(i + 1) % n]];
    normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()), (p.x() - q.x()) * (p.y() + q.y()));
  }
  int drop = 0;
  normal.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  std::vector<Vec2> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = Vec2(vertices[polygon[i]][u], vertices[polygon[i]][v]);
  double area = 0;
  for (size_t i = 0; i < n; ++i) area += p[i].x() * p[(i + 1) % n].y() - p[(i + 1) % n].x() * p[i].y();
  const double sign = area >= 0 ? 1.0 : -1.0;

  std::vector<size_t> left(n);
  for (size_t i = 0; i < n; ++i) left[i] = i;
  while (left.size() > 3) {
    const size_t m = left.size();
    bool clipped = false;
    // Trying vertex 1 first makes a convex polygon come out as the fan from vertex 0, as before.
    for (size_t t = 0; t < m && !clipped; ++t) {
      const size_t k = (t + 1) % m;
      const size_t a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
      if (sign * cross(p[a], p[b], p[c]) <= 0) continue;  // reflex or collinear: not an ear
      bool empty = true;
      for (size_t j = 0; j < m && empty; ++j) {
        const size_t w = left[j];
        if (w == a || w == b || w == c || p[w] == p[a] || p[w] == p[b] || p[w] == p[c]) continue;
        empty = !in_triangle(p[w], p[a], p[b], p[c], sign);
      }
      if (!empty) continue;
      emit(a, b, c);
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) break;  // degenerate or self-intersecting: finish as a fan
  }
  for (size_t k = 1; k + 1 < left.size(); ++k) emit(left[0], left[k], left[k + 1]);
  return triangles;
}

}  // namespace dfnf
