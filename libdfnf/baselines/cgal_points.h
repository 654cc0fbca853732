#pragma once
/// \file
/// Conversions between dfnf's point vectors and CGAL's (point, normal) pairs. Internal to the
/// CGAL translation units of baselines/: CGAL headers stay out of every other file.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <utility>
#include <vector>

#include "core/types.h"

namespace dfnf::cgal {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using PointWithNormal = std::pair<Point, Vector>;
using PointMap = CGAL::First_of_pair_property_map<PointWithNormal>;
using NormalMap = CGAL::Second_of_pair_property_map<PointWithNormal>;

#ifdef CGAL_LINKED_WITH_TBB
using Concurrency = CGAL::Parallel_tag;
#else
using Concurrency = CGAL::Sequential_tag;
#endif

inline std::vector<PointWithNormal> to_cgal(const Points& points, const Normals* normals = nullptr) {
  std::vector<PointWithNormal> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    out[i].first = Point(points[i].x(), points[i].y(), points[i].z());
    if (normals) out[i].second = Vector((*normals)[i].x(), (*normals)[i].y(), (*normals)[i].z());
  }
  return out;
}

inline Vec3 position(const PointWithNormal& p) { return Vec3(p.first.x(), p.first.y(), p.first.z()); }

/// Unit normal; a zero vector (a failed fit) becomes +z so that every output stays unit.
inline Vec3 unit_normal(const PointWithNormal& p) {
  const Vec3 n(p.second.x(), p.second.y(), p.second.z());
  const double length = n.norm();
  return length > 0 && std::isfinite(length) ? Vec3(n / length) : Vec3::UnitZ();
}

}  // namespace dfnf::cgal
