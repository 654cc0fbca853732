#include "render/point_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "geometry/average_spacing.h"

namespace dfnf {

View frame_points(const Points& points, const Vec3& from, const Vec3& up) {
  if (points.empty()) throw Error("render: no points to frame");
  View view;
  const Vec3 toward = from.normalized();
  Vec3 right = up.cross(toward);
  if (right.norm() < 1e-9) right = Vec3::UnitX().cross(toward);
  right.normalize();
  const Vec3 screen_up = toward.cross(right);
  view.axes.row(0) = right.transpose();
  view.axes.row(1) = screen_up.transpose();
  view.axes.row(2) = toward.transpose();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  view.center = (lo + hi) / 2;
  double extent = 0;
  for (const Vec3& p : points) {
    const Vec3 s = view.axes * (p - view.center);
    extent = std::max({extent, std::abs(s.x()), std::abs(s.y())});
  }
  view.half_extent = std::max(extent, 1e-12) * 1.05;
  return view;
}

Canvas render_points(const Points& points, const Normals& normals, const std::vector<Rgb>& colors, const View& view,
                     const RenderParams& params) {
  if (!normals.empty() && normals.size() != points.size())
    throw Error("render: " + std::to_string(normals.size()) + " normals for " + std::to_string(points.size()) + " points");
  if (!colors.empty() && colors.size() != points.size())
    throw Error("render: " + std::to_string(colors.size()) + " colours for " + std::to_string(points.size()) + " points");
  Canvas canvas(params.width, params.height, params.background);
  if (points.empty()) return canvas;
  const double scale = std::min(params.width, params.height) / (2 * view.half_extent);  // pixels per unit
  double radius = params.splat_radius;
  if (radius <= 0) {
    double spacing = 0;
    if (points.size() > 8) spacing = compute_average_spacing(points);
    radius = std::clamp(0.9 * spacing * scale, 1.5, 6.0);
  }
  const Vec3 light = params.light.normalized();
  const Vec3 half_vector = (light + Vec3::UnitZ()).normalized();
  std::vector<float> depth(static_cast<size_t>(params.width) * params.height, -std::numeric_limits<float>::infinity());
  const int reach = static_cast<int>(std::ceil(radius));
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3 s = view.axes * (points[i] - view.center);
    const double cx = params.width / 2.0 + s.x() * scale, cy = params.height / 2.0 - s.y() * scale;
    Rgb base = colors.empty() ? Rgb{176, 190, 212} : colors[i];
    double shade = 1.0, specular = 0.0;
    if (!normals.empty()) {
      const Vec3 n = view.axes * normals[i];
      shade = 0.25 + 0.75 * std::abs(n.dot(light));
      specular = 0.25 * std::pow(std::abs(n.dot(half_vector)), 24);
    }
    const auto lit = [&](uint8_t c) {
      return static_cast<uint8_t>(std::clamp(c * shade + 255 * specular, 0.0, 255.0));
    };
    const Rgb color{lit(base.r), lit(base.g), lit(base.b)};
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int x = static_cast<int>(std::lround(cx)) + dx, y = static_cast<int>(std::lround(cy)) + dy;
        if (x < 0 || y < 0 || x >= params.width || y >= params.height) continue;
        if (dx * dx + dy * dy > radius * radius) continue;
        float& z = depth[static_cast<size_t>(y) * params.width + x];
        if (s.z() <= z) continue;
        z = static_cast<float>(s.z());
        canvas.set(x, y, color);
      }
  }
  return canvas;
}

}  // namespace dfnf
