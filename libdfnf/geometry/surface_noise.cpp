#include "geometry/surface_noise.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"

namespace dfnf {

namespace {

constexpr int kQuadricTerms = 6;

struct Frame {
  Vec3 origin;
  Mat3 axes;     // columns: the eigenvectors of the spread, ascending (the first is the normal)
  double scale;  // the neighbourhood's extent, so that the normal equations stay well conditioned
};

// The PCA frame of `points[neighbors]` about their centroid; false where they are collinear or
// repeated (no surface to fit).
bool principal_frame(const Points& points, const std::vector<Neighbor>& neighbors, Frame& frame) {
  const double m = static_cast<double>(neighbors.size());
  Vec3 centroid = Vec3::Zero();
  for (const Neighbor& nb : neighbors) centroid += points[nb.first];
  centroid /= m;
  Mat3 covariance = Mat3::Zero();
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = points[nb.first] - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(covariance);
  const Vec3 spread = eigen.eigenvalues();
  if (!(spread(1) > 1e-12 * spread(2))) return false;
  frame = {centroid, eigen.eigenvectors(), std::sqrt(spread(2) / m)};
  return true;
}

// s_p of the quadric height fit (see the header) to `points[neighbors]` in `frame`, or a negative
// value where the fit is degenerate.
double quadric_residual(const Points& points, const std::vector<Neighbor>& neighbors, const Frame& frame) {
  const size_t m = neighbors.size();
  Eigen::MatrixXd design(m, kQuadricTerms);
  Eigen::VectorXd height(m);
  for (size_t j = 0; j < m; ++j) {
    const Vec3 local = frame.axes.transpose() * (points[neighbors[j].first] - frame.origin) / frame.scale;
    const double x = local(2), y = local(1);  // the two largest spreads span the surface
    design.row(static_cast<Eigen::Index>(j)) << x * x, x * y, y * y, x, y, 1.0;
    height(static_cast<Eigen::Index>(j)) = local(0);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < kQuadricTerms) return -1;
  const Eigen::VectorXd residual = design * qr.solve(height) - height;
  return frame.scale * std::sqrt(residual.squaredNorm() / static_cast<double>(m - kQuadricTerms));
}

// Keeps the `m` entries of `ball` nearest to `p` in the tangent plane of `frame`.
void keep_cylinder(const Points& points, const Vec3& p, const Frame& frame, size_t m, std::vector<Neighbor>& ball) {
  const Vec3 normal = frame.axes.col(0);
  for (Neighbor& nb : ball) {
    const Vec3 d = points[nb.first] - p;
    const double along = d.dot(normal);
    nb.second = d.squaredNorm() - along * along;  // squared tangential distance
  }
  if (ball.size() <= m) return;
  std::nth_element(ball.begin(), ball.begin() + static_cast<std::ptrdiff_t>(m - 1), ball.end(),
                   [](const Neighbor& a, const Neighbor& b) {
                     return a.second < b.second || (a.second == b.second && a.first < b.first);
                   });
  ball.resize(m);
}

double median_sigma(std::vector<double>& samples, int k) {
  samples.erase(std::remove_if(samples.begin(), samples.end(), [](double s) { return !(s >= 0); }), samples.end());
  if (samples.empty()) return 0;
  const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
  std::nth_element(samples.begin(), middle, samples.end());
  return surface_noise_from_median(*middle, k);
}

}  // namespace

namespace {

// σ̂ at the scale of params.k alone.
double noise_at_one_scale(const Points& points, const KdTree& tree, const SurfaceNoiseParams& params,
                          const std::vector<uint8_t>* typical) {
  const size_t stride = surface_noise_stride(points.size(), params);
  std::vector<size_t> sampled;
  for (size_t i = 0; i < points.size(); i += stride)
    if (!typical || (*typical)[i]) sampled.push_back(i);
  std::vector<double> samples = surface_noise_samples(points, tree, sampled, params, 0);
  double sigma = median_sigma(samples, params.k);
  for (int pass = 0; pass < params.refinements && sigma > 0; ++pass) {
    samples = surface_noise_samples(points, tree, sampled, params, params.height_span * sigma);
    sigma = median_sigma(samples, params.k);
  }
  return sigma;
}

}  // namespace

double combine_noise_scales(double coarse, double fine, double r_avg, const SurfaceNoiseParams& params) {
  if (params.fine_k == 0 || !(r_avg > 0)) return coarse;
  const double expected = std::max(0.5, params.fine_ratio - params.fine_slope * coarse / r_avg);
  return std::min(coarse, fine / expected);
}

double estimate_surface_noise(const Points& points, const SurfaceNoiseParams& params,
                              const std::vector<uint8_t>* typical) {
  if (params.k < kQuadricTerms + 1)
    throw Error("surface noise: k = " + std::to_string(params.k) + " neighbours cannot fit a quadric; 7 or more");
  if (params.fine_k != 0 && (params.fine_k < kQuadricTerms + 1 || !(params.fine_ratio > 0) || !(params.fine_slope >= 0)))
    throw Error("surface noise: fine_k = " + std::to_string(params.fine_k) +
                " must be 0 or 7 or more, fine_ratio above 0 and fine_slope 0 or more");
  if (params.refinements < 0 || !(params.height_span > 0) || params.max_samples == 0)
    throw Error("surface noise: refinements must be 0 or more, height_span above 0 and max_samples at least 1");
  if (points.size() <= static_cast<size_t>(params.k))
    throw Error("surface noise: the cloud has " + std::to_string(points.size()) + " points; k = " +
                std::to_string(params.k) + " neighbours need more");
  const KdTree tree(points);
  const double coarse = noise_at_one_scale(points, tree, params, typical);
  if (params.fine_k == 0) return coarse;
  SurfaceNoiseParams fine = params;
  fine.k = params.fine_k;
  return combine_noise_scales(coarse, noise_at_one_scale(points, tree, fine, typical),
                              compute_average_spacing(points, tree), params);
}

size_t surface_noise_stride(size_t points, const SurfaceNoiseParams& params) {
  return (points + params.max_samples - 1) / params.max_samples;
}

double surface_noise_from_median(double median, int k) {
  // s_p² is σ²·χ²_ν/ν, ν = m − 6, whose median is about σ²(1 − 2/(9ν))³ (Wilson–Hilferty).
  const double dof = static_cast<double>(k + 1 - kQuadricTerms);
  return median / std::pow(1 - 2 / (9 * dof), 1.5);
}

std::vector<double> surface_noise_samples(const Points& points, const KdTree& tree, const std::vector<size_t>& rows,
                                          const SurfaceNoiseParams& params, double height, std::vector<double>* reaches) {
  const size_t m = static_cast<size_t>(params.k) + 1;
  const long n = static_cast<long>(rows.size());
  std::vector<double> samples(rows.size(), -1.0);
  if (reaches) reaches->assign(rows.size(), std::numeric_limits<double>::infinity());
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> found;
    Frame frame;
#pragma omp for schedule(dynamic, 256)
    for (long i = 0; i < n; ++i) {
      const Vec3& p = points[rows[static_cast<size_t>(i)]];
      tree.knn_search(p, m, found);
      if (found.size() < m) continue;  // too few points: no sample, and an infinite reach
      const double reach = height > 0 ? std::sqrt(found.back().second + height * height) * (1 + 1e-12)
                                      : std::sqrt(found.back().second);
      if (reaches) (*reaches)[static_cast<size_t>(i)] = reach;
      if (height > 0) {
        tree.radius_search(p, reach, found);
        if (!principal_frame(points, found, frame)) continue;
        keep_cylinder(points, p, frame, m, found);
      } else if (!principal_frame(points, found, frame)) {
        continue;
      }
      samples[static_cast<size_t>(i)] = quadric_residual(points, found, frame);
    }
  }
  return samples;
}

}  // namespace dfnf
