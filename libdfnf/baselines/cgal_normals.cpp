// CGAL's jet and VCM normal estimators. CGAL lives in this translation unit (and
// cgal_filters.cpp) alone: each costs about 30 s and 1.6 GB to compile.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/vcm_estimate_normals.h>

#include <fmt/format.h>

#include "baselines/cgal_points.h"
#include "baselines/normal_baselines.h"
#include "core/error.h"

namespace dfnf {

namespace {

Normals unit_normals(const std::vector<cgal::PointWithNormal>& cloud) {
  Normals normals(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) normals[i] = cgal::unit_normal(cloud[i]);
  return normals;
}

}  // namespace

Normals jet_normals(const Points& points, const JetNormalParams& params) {
  if (params.k < 3 || points.size() <= static_cast<size_t>(params.k))
    throw Error(fmt::format("jet normals: {} points are too few for k = {}", points.size(), params.k));
  auto cloud = cgal::to_cgal(points);
  CGAL::jet_estimate_normals<cgal::Concurrency>(
      cloud, static_cast<unsigned>(params.k),
      CGAL::parameters::point_map(cgal::PointMap()).normal_map(cgal::NormalMap()).degree_fitting(params.degree));
  return unit_normals(cloud);
}

Normals vcm_normals(const Points& points, double r_avg, const VcmNormalParams& params) {
  if (points.size() < 8) throw Error(fmt::format("VCM normals: {} points are too few", points.size()));
  if (!(r_avg > 0)) throw Error("VCM normals: the average spacing is zero (all points identical?)");
  // VCM builds a Delaunay triangulation, which needs exact predicates: with Simple_cartesian it
  // corrupts its own lists on noisy input and crashes.
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Pair = std::pair<Epick::Point_3, Epick::Vector_3>;
  std::vector<Pair> cloud(points.size());
  for (size_t i = 0; i < points.size(); ++i) cloud[i].first = Epick::Point_3(points[i].x(), points[i].y(), points[i].z());
  // The radius overload with a double: the integer-k overload sums into memory it never
  // zeroes in CGAL 5.5 (docs/platform.md).
  const double convolution_radius = params.convolution_radius * r_avg;
  CGAL::vcm_estimate_normals(cloud, params.offset_radius * r_avg, convolution_radius,
                             CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Pair>())
                                 .normal_map(CGAL::Second_of_pair_property_map<Pair>())
                                 .geom_traits(Epick()));
  Normals normals(points.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 n(cloud[i].second.x(), cloud[i].second.y(), cloud[i].second.z());
    normals[i] = n.norm() > 0 && n.allFinite() ? Vec3(n.normalized()) : Vec3::UnitZ();
  }
  return normals;
}

}  // namespace dfnf
