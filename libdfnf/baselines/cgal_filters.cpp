// CGAL's jet smoothing, bilateral smoothing and WLOP. CGAL lives in this translation unit (and
// cgal_normals.cpp) alone.
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <fmt/format.h>

#include <iterator>

#include "baselines/cgal_points.h"
#include "baselines/position_baselines.h"
#include "core/error.h"

namespace dfnf {

namespace {

void require_points(const char* what, const Points& points, int k) {
  if (k < 3 || points.size() <= static_cast<size_t>(k))
    throw Error(fmt::format("{}: {} points are too few for k = {}", what, points.size(), k));
}

}  // namespace

Points jet_smooth(const Points& points, const JetSmoothParams& params) {
  require_points("jet smoothing", points, params.k);
  auto cloud = cgal::to_cgal(points);
  CGAL::jet_smooth_point_set<cgal::Concurrency>(
      cloud, static_cast<unsigned>(params.k), CGAL::parameters::point_map(cgal::PointMap()).degree_fitting(params.degree));
  Points out(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) out[i] = cgal::position(cloud[i]);
  return out;
}

Points bilateral_smooth(const Points& points, Normals& normals, const BilateralSmoothParams& params) {
  require_points("bilateral smoothing", points, params.k);
  if (normals.size() != points.size()) throw Error("bilateral smoothing: one initial normal per point is needed");
  auto cloud = cgal::to_cgal(points, &normals);
  for (int iteration = 0; iteration < params.iterations; ++iteration)
    CGAL::bilateral_smooth_point_set<cgal::Concurrency>(
        cloud, static_cast<unsigned>(params.k),
        CGAL::parameters::point_map(cgal::PointMap()).normal_map(cgal::NormalMap()).sharpness_angle(params.sharpness_deg));
  Points out(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    out[i] = cgal::position(cloud[i]);
    normals[i] = cgal::unit_normal(cloud[i]);
  }
  return out;
}

Points wlop(const Points& points, double r_avg, const WlopParams& params) {
  if (points.size() < 8) throw Error(fmt::format("WLOP: {} points are too few", points.size()));
  if (!(r_avg > 0)) throw Error("WLOP: the average spacing is zero (all points identical?)");
  std::vector<cgal::Point> input(points.size()), output;
  for (size_t i = 0; i < points.size(); ++i) input[i] = cgal::Point(points[i].x(), points[i].y(), points[i].z());
  output.reserve(points.size());
  // WLOP shuffles `input` in place; it is our copy.
  CGAL::wlop_simplify_and_regularize_point_set<cgal::Concurrency>(
      input, std::back_inserter(output),
      CGAL::parameters::select_percentage(100.0)
          .neighbor_radius(params.radius * r_avg)
          .number_of_iterations(static_cast<unsigned>(params.iterations))
          .require_uniform_sampling(false));
  Points out(output.size());
  for (size_t i = 0; i < output.size(); ++i) out[i] = Vec3(output[i].x(), output[i].y(), output[i].z());
  return out;
}

}  // namespace dfnf
