#include "baselines/normal_baselines.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"

namespace dfnf {

namespace {

double measure_spacing(const Points& points, int threads) {
  AverageSpacingParams spacing;
  spacing.threads = threads;
  return compute_average_spacing(points, spacing);
}

}  // namespace

const std::vector<std::string>& normal_baseline_names() {
  static const std::vector<std::string> names{"pca", "jet", "vcm", "bf"};
  return names;
}

Normals pca_normals(const Points& points, const PcaNormalParams& params, int threads) {
  if (params.k < 3 || points.size() <= static_cast<size_t>(params.k))
    throw Error(fmt::format("PCA normals: {} points are too few for k = {}", points.size(), params.k));
  const KdTree tree(points);
  Normals normals(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> found;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      tree.knn_search(points[i], static_cast<size_t>(params.k), found);
      // About the neighbourhood's centroid (Hoppe), in coordinates relative to p_i so that
      // large offsets cost no precision.
      Vec3 mean = Vec3::Zero();
      for (const Neighbor& nb : found) mean += points[nb.first] - points[i];
      mean /= static_cast<double>(found.size());
      Mat3 covariance = Mat3::Zero();
      for (const Neighbor& nb : found) {
        const Vec3 d = points[nb.first] - points[i] - mean;
        covariance += d * d.transpose();
      }
      const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
      const Vec3 normal = solver.eigenvectors().col(0);  // smallest eigenvalue
      normals[i] = normal.allFinite() && normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::UnitZ();
    }
  }
  return normals;
}

Normals bilateral_normals(const Points& points, double r_avg, const BilateralNormalParams& params, int threads) {
  if (!(r_avg > 0)) throw Error("bilateral normals: the average spacing is zero (all points identical?)");
  if (params.iterations < 0 || !(params.sigma_deg > 0) || !(params.radius > 0))
    throw Error("bilateral normals: radius and sigma must be positive, iterations ≥ 0");
  Normals normals = pca_normals(points, params.initial, threads);
  const double h = params.radius * r_avg;
  const double spatial = 1.0 / ((h / 2) * (h / 2));
  const double angular = 1.0 / (1.0 - std::cos(params.sigma_deg * M_PI / 180.0));
  const KdTree tree(points);
  const long n = static_cast<long>(points.size());
  const int team = resolve_threads(threads);
  // Neighbourhoods once, with their spatial weights; positions do not move here.
  std::vector<std::vector<std::pair<uint32_t, float>>> neighborhoods(points.size());
#pragma omp parallel num_threads(team)
  {
    std::vector<Neighbor> found;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) {
      tree.radius_search(points[i], h, found);
      auto& hood = neighborhoods[i];
      hood.reserve(found.size());
      for (const Neighbor& nb : found)
        hood.emplace_back(static_cast<uint32_t>(nb.first), static_cast<float>(std::exp(-nb.second * spatial)));
    }
  }
  Normals next(points.size());
  for (int iteration = 0; iteration < params.iterations; ++iteration) {
#pragma omp parallel for schedule(dynamic, 256) num_threads(team)
    for (long i = 0; i < n; ++i) {
      Vec3 sum = Vec3::Zero();
      for (const auto& [j, theta] : neighborhoods[i]) {
        const double c = normals[i].dot(normals[j]);
        const double t = (1.0 - std::abs(c)) * angular;
        sum += theta * std::exp(-t * t) * (c < 0 ? -1.0 : 1.0) * normals[j];
      }
      next[i] = sum.norm() > 0 ? Vec3(sum.normalized()) : normals[i];
    }
    normals.swap(next);
  }
  return normals;
}

Normals estimate_baseline_normals(const std::string& method, const Points& points, const NormalBaselineParams& params) {
  if (method == "pca") return pca_normals(points, params.pca, params.threads);
  if (method == "jet") return jet_normals(points, params.jet);
  if (method == "vcm") return vcm_normals(points, measure_spacing(points, params.threads), params.vcm);
  if (method == "bf") return bilateral_normals(points, measure_spacing(points, params.threads), params.bilateral, params.threads);
  throw Error("unknown normal estimator '" + method + "' (known: pca, jet, vcm, bf)");
}

}  // namespace dfnf
