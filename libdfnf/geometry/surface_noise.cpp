#include "geometry/surface_noise.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

namespace {

constexpr int kQuadricTerms = 6;

// The residual scale s_i of a quadric height fit to `neighbors` (see the header), or a negative
// value where the neighbourhood is degenerate.
double quadric_residual(const Points& points, const std::vector<Neighbor>& neighbors) {
  const size_t m = neighbors.size();
  Vec3 centroid = Vec3::Zero();
  for (const Neighbor& nb : neighbors) centroid += points[nb.first];
  centroid /= static_cast<double>(m);
  Mat3 covariance = Mat3::Zero();
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = points[nb.first] - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  const Vec3 spread = eigen.eigenvalues();  // ascending
  if (!(spread(1) > 1e-12 * spread(2))) return -1;  // collinear or repeated: no surface to fit
  const Mat3 axes = eigen.eigenvectors();
  // Scaled by the neighbourhood's extent, so that the normal equations stay well conditioned.
  const double scale = std::sqrt(spread(2) / static_cast<double>(m));
  Eigen::MatrixXd design(m, kQuadricTerms);
  Eigen::VectorXd height(m);
  for (size_t j = 0; j < m; ++j) {
    const Vec3 local = axes.transpose() * (points[neighbors[j].first] - centroid) / scale;
    const double x = local(2), y = local(1);  // the two largest spreads span the surface
    design.row(static_cast<Eigen::Index>(j)) << x * x, x * y, y * y, x, y, 1.0;
    height(static_cast<Eigen::Index>(j)) = local(0);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < kQuadricTerms) return -1;
  const Eigen::VectorXd residual = design * qr.solve(height) - height;
  return scale * std::sqrt(residual.squaredNorm() / static_cast<double>(m - kQuadricTerms));
}

}  // namespace

double estimate_surface_noise(const Points& points, const SurfaceNoiseParams& params) {
  if (params.k < kQuadricTerms + 1)
    throw Error("surface noise: k = " + std::to_string(params.k) + " neighbours cannot fit a quadric; 7 or more");
  if (points.size() <= static_cast<size_t>(params.k))
    throw Error("surface noise: the cloud has " + std::to_string(points.size()) + " points; k = " +
                std::to_string(params.k) + " neighbours need more");
  const KdTree tree(points);
  const long n = static_cast<long>(points.size());
  std::vector<double> samples(points.size(), -1.0);
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> found;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) {
      tree.knn_search(points[i], static_cast<size_t>(params.k) + 1, found);
      samples[i] = quadric_residual(points, found);
    }
  }
  samples.erase(std::remove_if(samples.begin(), samples.end(), [](double s) { return !(s >= 0); }), samples.end());
  if (samples.empty()) return 0;
  const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), middle, samples.end());
  // s_i² is σ²·χ²_ν/ν, ν = m − 6, whose median is about σ²(1 − 2/(9ν))³ (Wilson–Hilferty).
  const double dof = static_cast<double>(params.k + 1 - kQuadricTerms);
  return *middle / std::pow(1 - 2 / (9 * dof), 1.5);
}

}  // namespace dfnf
