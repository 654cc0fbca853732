#include "filter/position_update.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

void update_positions(Points& points, const Normals& normals, const PositionUpdateParams& params) {
  const long n = static_cast<long>(points.size());
  if (normals.size() != points.size())
    throw Error("position update: " + std::to_string(normals.size()) + " normals for " + std::to_string(n) + " points");
  if (params.k < 1 || n <= params.k)
    throw Error("position update: the cloud has " + std::to_string(n) + " points; k = " + std::to_string(params.k) +
                " neighbours need more");
  const int threads = resolve_threads(params.threads);
  const size_t k = static_cast<size_t>(params.k);
  // Neighbourhoods and weights, fixed for this call.
  std::vector<uint32_t> neighbors(static_cast<size_t>(n) * k);
  std::vector<float> weights(static_cast<size_t>(n) * k);
  {
    const KdTree tree(points);
#pragma omp parallel num_threads(threads)
    {
      std::vector<Neighbor> found;
#pragma omp for schedule(static)
      for (long i = 0; i < n; ++i) {
        tree.knn_search(points[i], k + 1, found);
        size_t slot = 0;
        for (const Neighbor& nb : found) {
          if (nb.first == static_cast<size_t>(i) || slot == k) continue;
          const size_t j = nb.first;
          double w = 1.0;
          if (params.normal_sigma > 0) {
            const double c = normals[i].dot(normals[j]);
            w = std::exp(-(1.0 - c * c) / (params.normal_sigma * params.normal_sigma));
          }
          neighbors[i * k + slot] = static_cast<uint32_t>(j);
          weights[i * k + slot] = static_cast<float>(w);
          ++slot;
        }
        for (; slot < k; ++slot) {  // duplicates of the point itself: no pull
          neighbors[i * k + slot] = static_cast<uint32_t>(i);
          weights[i * k + slot] = 0.0f;
        }
      }
    }
  }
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

}  // namespace dfnf
