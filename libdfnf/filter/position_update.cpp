#include "filter/position_update.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/exact_sum.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

// The k nearest neighbours of every point, itself excluded; a point with fewer gets itself in
// the spare slots.
std::vector<uint32_t> nearest_neighbor_table(const Points& points, int k_neighbors, int threads) {
  const size_t k = static_cast<size_t>(k_neighbors);
  const long n = static_cast<long>(points.size());
  std::vector<uint32_t> neighbors(points.size() * k);
  const KdTree tree(points);
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> found;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      tree.knn_search(points[i], k + 1, found);
      size_t slot = 0;
      for (const Neighbor& nb : found)
        if (nb.first != static_cast<size_t>(i) && slot < k) neighbors[i * k + slot++] = static_cast<uint32_t>(nb.first);
      for (; slot < k; ++slot) neighbors[i * k + slot] = static_cast<uint32_t>(i);
    }
  }
  return neighbors;
}

NormalNoiseSamples normal_noise_samples(const Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                                        int k_neighbors, const std::vector<size_t>* rows, int threads) {
  const size_t k = static_cast<size_t>(k_neighbors);
  const long n = static_cast<long>(rows ? rows->size() : points.size());
  NormalNoiseSamples samples;
  samples.offsets.resize(static_cast<size_t>(n));
  samples.spacings.resize(static_cast<size_t>(n));
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<double> along(k);
#pragma omp for schedule(static)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
      double spacing = 0;
      for (size_t s = 0; s < k; ++s) {
        const Vec3 d = points[neighbors[i * k + s]] - points[i];
        along[s] = std::abs(normals[i].dot(d));
        spacing += d.norm();
      }
      std::nth_element(along.begin(), along.begin() + static_cast<std::ptrdiff_t>(k / 2), along.end());
      samples.offsets[static_cast<size_t>(r)] = along[k / 2];
      samples.spacings[static_cast<size_t>(r)] = spacing / static_cast<double>(k);
    }
  }
  return samples;
}

namespace {

// σ̂ and ρ (see NormalNoise) from a table of k neighbours per point.
NormalNoise noise_from_neighbors(const Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                                 size_t k, int threads, const std::vector<uint8_t>* typical = nullptr) {
  NormalNoiseSamples samples = normal_noise_samples(points, normals, neighbors, static_cast<int>(k), nullptr, threads);
  std::vector<double>& offsets = samples.offsets;
  // An exact sum, the same bits for any thread count or split into tiles (core/exact_sum.h).
  // Only the typical points count, when flagged (a far cluster's offsets would lower σ̂).
  ExactSum spacing_sum;
  size_t kept = 0;
  for (size_t i = 0; i < samples.spacings.size(); ++i)
    if (!typical || (*typical)[i]) {
      spacing_sum.add(samples.spacings[i]);
      offsets[kept++] = offsets[i];
    }
  if (kept == 0) return {};
  offsets.resize(kept);
  // A pair's offset along n_i is N(0, 2σ²) on one sheet, whose median |·| is 0.954σ; the median
  // over the neighbours ignores a far sheet that holds fewer than half of them.
  auto middle = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
  std::nth_element(offsets.begin(), middle, offsets.end());
  return {*middle / kMedianOffsetPerSigma, spacing_sum.value() / static_cast<double>(kept)};
}

// Scales every weight by exp(−((n_i·d)² + (n_k·d)²) / (2σ_d²)), d = p_k − p_i: a neighbour
// further off the point's plane than the noise explains lies on another sheet (the far wall
// of a thin part, whose normals are parallel and so pass the normal weight).
// σ_d = max(sheet_scale·σ̂, min_sheet·ρ) (see the header).
void apply_sheet_weights(const Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                         std::vector<float>& weights, size_t k, const PositionUpdateParams& params, int threads,
                         const NormalNoise& measured) {
  if (params.sheet_scale <= 0) return;
  const long n = static_cast<long>(points.size());
  const double noise = measured.sigma, spacing = measured.spacing;
  const double sigma = std::max(params.sheet_scale * noise, params.min_sheet * spacing);
  const double inv = 1 / (2 * sigma * sigma);
#pragma omp parallel num_threads(threads)
  {
    std::vector<double> exponents(k);
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      double least = std::numeric_limits<double>::infinity();
      for (size_t s = 0; s < k; ++s) {
        const Vec3 d = points[neighbors[i * k + s]] - points[i];
        const double a = normals[i].dot(d), b = normals[neighbors[i * k + s]].dot(d);
        exponents[s] = (a * a + b * b) * inv;
        if (weights[i * k + s] > 0) least = std::min(least, exponents[s]);
      }
      // Relative to the nearest sheet, so that a point far off every neighbour's plane (an
      // outlier, or a noisy point in a later round) still moves.
      for (size_t s = 0; s < k; ++s)
        if (weights[i * k + s] > 0) weights[i * k + s] *= static_cast<float>(std::exp(-(exponents[s] - least)));
    }
  }
}

}  // namespace

NormalNoise estimate_normal_noise(const Points& points, const Normals& normals, int k, int threads) {
  if (normals.size() != points.size())
    throw Error("noise estimate: " + std::to_string(normals.size()) + " normals for " + std::to_string(points.size()) +
                " points");
  if (k < 1 || points.size() <= static_cast<size_t>(k))
    throw Error("noise estimate: the cloud has " + std::to_string(points.size()) + " points; k = " + std::to_string(k) +
                " neighbours need more");
  const int resolved = resolve_threads(threads);
  const size_t kk = static_cast<size_t>(k);
  return noise_from_neighbors(points, normals, nearest_neighbor_table(points, k, resolved), kk, resolved);
}

void update_positions(Points& points, const Normals& normals, const PositionUpdateParams& params,
                      const std::vector<uint8_t>* typical) {
  const long n = static_cast<long>(points.size());
  if (normals.size() != points.size())
    throw Error("position update: " + std::to_string(normals.size()) + " normals for " + std::to_string(n) + " points");
  if (params.k < 1 || n <= params.k)
    throw Error("position update: the cloud has " + std::to_string(n) + " points; k = " + std::to_string(params.k) +
                " neighbours need more");
  if (typical && typical->size() != points.size())
    throw Error("position update: " + std::to_string(typical->size()) + " typical flags for " + std::to_string(n) + " points");
  const int threads = resolve_threads(params.threads);
  const size_t k = static_cast<size_t>(params.k);
  // Neighbourhoods and weights, fixed for this call; a spare slot (the point itself) pulls nothing.
  const std::vector<uint32_t> neighbors = nearest_neighbor_table(points, params.k, threads);
  const NormalNoise noise =
      params.sheet_scale > 0 ? noise_from_neighbors(points, normals, neighbors, k, threads, typical) : NormalNoise{};
  update_positions_given_noise(points, normals, neighbors, noise, params);
}

void update_positions_given_noise(Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                                  const NormalNoise& noise, const PositionUpdateParams& params) {
  const long n = static_cast<long>(points.size());
  const int threads = resolve_threads(params.threads);
  const size_t k = static_cast<size_t>(params.k);
  std::vector<float> weights(static_cast<size_t>(n) * k);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i)
    for (size_t slot = 0; slot < k; ++slot) {
      const size_t j = neighbors[i * k + slot];
      double w = j == static_cast<size_t>(i) ? 0.0 : 1.0;
      if (w > 0 && params.normal_sigma > 0) {
        const double c = normals[i].dot(normals[j]);
        w = std::exp(-(1.0 - c * c) / (params.normal_sigma * params.normal_sigma));
      }
      weights[i * k + slot] = static_cast<float>(w);
    }
  apply_sheet_weights(points, normals, neighbors, weights, k, params, threads, noise);
  Points next(points.size());
  for (int iteration = 0; iteration < params.iterations; ++iteration) {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i) {
      const Vec3& p = points[i];
      const Vec3& ni = normals[i];
      Vec3 step = Vec3::Zero();
      double total = 0;
      for (size_t s = 0; s < k; ++s) {
        const size_t j = neighbors[i * k + s];
        const double w = weights[i * k + s];
        if (w <= 0) continue;
        const Vec3 d = points[j] - p;
        step += w * (normals[j] * normals[j].dot(d) + ni * ni.dot(d));
        total += w;
      }
      next[i] = total > 0 ? Vec3(p + step / (3.0 * total)) : p;
    }
    points.swap(next);
  }
}

Vec3 project_onto_planes(Vec3 p, const Points& neighbors, const Normals& normals, int iterations) {
  if (neighbors.empty()) return p;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Vec3 step = Vec3::Zero();
    for (size_t j = 0; j < neighbors.size(); ++j) step += normals[j] * normals[j].dot(neighbors[j] - p);
    p += step / static_cast<double>(neighbors.size());
  }
  return p;
}

}  // namespace dfnf
