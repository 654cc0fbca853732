#include "patch/height_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"
#include "geometry/pca_frame.h"

namespace dfnf {

HeightMapGenerator::HeightMapGenerator(const Points& cloud, const KdTree& tree, double r_avg,
                                       const HeightMapParams& params)
    : cloud_(cloud), tree_(tree), params_(params), radius_(params.radius_scale * r_avg) {
  if (!(r_avg > 0) || !std::isfinite(r_avg)) throw Error("height map: r_avg must be a positive number");
  if (params.size < 2) throw Error("height map: size must be at least 2");
  if (!(params.radius_scale > 0) || !(params.eta_cells > 0) || !(params.sigma_ratio > 0))
    throw Error("height map: radius_scale, eta_cells and sigma_ratio must be positive");
  if (static_cast<long>(cloud.size()) < params.min_points)
    throw Error("the cloud has " + std::to_string(cloud.size()) + " points; a height-map patch needs at least " +
                std::to_string(params.min_points));
  const double sigma = params.eta_cells / params.sigma_ratio;
  reach_ = static_cast<int>(std::ceil(params.eta_cells));
  for (int dy = -reach_; dy <= reach_; ++dy) {
    KernelRow row{dy, -1, std::vector<float>(2 * reach_ + 1, 0.0f)};
    for (int dx = -reach_; dx <= reach_; ++dx) {
      const double d2 = dx * dx + dy * dy;
      if (d2 < params.eta_cells * params.eta_cells) {  // ‖c_i − c_k‖ < η, strictly
        row.weights[dx + reach_] = static_cast<float>(std::exp(-d2 / (sigma * sigma)));
        row.half_width = std::max(row.half_width, std::abs(dx));
      }
    }
    if (row.half_width >= 0) kernel_.push_back(std::move(row));
  }
}

bool HeightMapGenerator::compute_one(const Vec3& center, float* map, Mat3& frame, Workspace& ws) const {
  const int m = params_.size;
  const int cells = m * m;
  std::fill(map, map + cells, 0.0f);
  tree_.radius_search(center, radius_, ws.neighbors);
  if (static_cast<long>(ws.neighbors.size()) < params_.min_points) {
    frame = Mat3::Identity();
    return false;
  }
  frame = compute_pca_frame(cloud_, ws.neighbors, center, params_.frame_center).axes;

  ws.best_abs.assign(cells, INFINITY);
  ws.filled.clear();
  const double to_cell = m / (2.0 * radius_);
  const Eigen::Matrix3d frame_t = frame.transpose();
  for (const Neighbor& nb : ws.neighbors) {
    const Vec3 local = frame_t * (cloud_[nb.first] - center);
    const int col = std::clamp(static_cast<int>(std::floor((local.x() + radius_) * to_cell)), 0, m - 1);
    const int row = std::clamp(static_cast<int>(std::floor((local.y() + radius_) * to_cell)), 0, m - 1);
    const int cell = row * m + col;
    const float height = static_cast<float>(local.z() / radius_);
    if (std::isinf(ws.best_abs[cell])) ws.filled.push_back(cell);
    if (std::abs(height) < ws.best_abs[cell]) {
      ws.best_abs[cell] = std::abs(height);
      map[cell] = height;
    }
  }
  // Gaussian interpolation by splatting each filled cell onto the empty cells near it: the
  // filled cells are few (about |χ|), so this costs |χ|·|kernel| instead of m²·|kernel|.
  ws.numerator.assign(cells, 0.0f);
  ws.denominator.assign(cells, 0.0f);
  std::sort(ws.filled.begin(), ws.filled.end());  // fixed summation order
  for (int cell : ws.filled) {
    const int row = cell / m, col = cell % m;
    const float value = map[cell];
    for (const KernelRow& k : kernel_) {
      const int r = row + k.dy;
      if (r < 0 || r >= m) continue;
      const int c0 = std::max(0, col - k.half_width), c1 = std::min(m - 1, col + k.half_width);
      const float* __restrict w = k.weights.data() + reach_ - col;  // w[c] is the weight of column c
      float* __restrict num = ws.numerator.data() + r * m;
      float* __restrict den = ws.denominator.data() + r * m;
      for (int c = c0; c <= c1; ++c) {
        num[c] += w[c] * value;
        den[c] += w[c];
      }
    }
  }
  for (int cell = 0; cell < cells; ++cell)
    if (std::isinf(ws.best_abs[cell]) && ws.denominator[cell] > 0) map[cell] = ws.numerator[cell] / ws.denominator[cell];
  return true;
}

template <class CenterAt>
void HeightMapGenerator::run_parallel(size_t count, CenterAt center_at, float* maps, Mat3* frames,
                                      uint8_t* valid) const {
  const size_t cells = static_cast<size_t>(params_.size) * params_.size;
  const int threads = resolve_threads(params_.threads);
  const long n = static_cast<long>(count);
#pragma omp parallel num_threads(threads)
  {
    Workspace ws;
#pragma omp for schedule(dynamic, 16)
    for (long b = 0; b < n; ++b) {
      Mat3 frame;
      const bool ok = compute_one(center_at(b), maps + b * cells, frame, ws);
      if (frames) frames[b] = frame;
      if (valid) valid[b] = ok;
    }
  }
}

void HeightMapGenerator::compute_into(const Vec3* centers, size_t count, float* maps, Mat3* frames,
                                      uint8_t* valid) const {
  run_parallel(count, [centers](long b) -> const Vec3& { return centers[b]; }, maps, frames, valid);
}

void HeightMapGenerator::compute_into(const Index* indices, size_t count, float* maps, Mat3* frames,
                                      uint8_t* valid) const {
  for (size_t b = 0; b < count; ++b)
    if (indices[b] < 0 || static_cast<size_t>(indices[b]) >= cloud_.size())
      throw Error("height map: point index " + std::to_string(indices[b]) + " is out of range (the cloud has " +
                  std::to_string(cloud_.size()) + " points)");
  run_parallel(count, [this, indices](long b) -> const Vec3& { return cloud_[indices[b]]; }, maps, frames, valid);
}

namespace {
HeightMapBatch make_batch(size_t count, int m) {
  HeightMapBatch batch;
  batch.size = m;
  batch.maps.resize(count * m * m);
  batch.frames.resize(count);
  batch.valid.resize(count);
  return batch;
}
}  // namespace

HeightMapBatch HeightMapGenerator::compute(const std::vector<Index>& indices) const {
  HeightMapBatch batch = make_batch(indices.size(), params_.size);
  compute_into(indices.data(), indices.size(), batch.maps.data(), batch.frames.data(), batch.valid.data());
  return batch;
}

HeightMapBatch HeightMapGenerator::compute_at(const Points& centers) const {
  HeightMapBatch batch = make_batch(centers.size(), params_.size);
  compute_into(centers.data(), centers.size(), batch.maps.data(), batch.frames.data(), batch.valid.data());
  return batch;
}

}  // namespace dfnf
