#include "geometry/average_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

double compute_average_spacing(const Points& points, const KdTree& tree, const AverageSpacingParams& params,
                               std::vector<uint8_t>* typical) {
  const long n = static_cast<long>(points.size());
  if (params.k < 1) throw Error("average spacing: k must be at least 1");
  if (!(params.band >= 1)) throw Error("average spacing: band must be at least 1");
  if (n <= params.k)
    throw Error("the cloud has " + std::to_string(n) + " points; computing r_avg needs more than k = " +
                std::to_string(params.k));
  std::vector<double> per_point(static_cast<size_t>(n));
  const int threads = resolve_threads(params.threads);
#pragma omp parallel num_threads(threads)
  {
    std::vector<Neighbor> neighbors;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      tree.knn_search(points[i], static_cast<size_t>(params.k) + 1, neighbors);  // +1: the point itself
      double sum = 0;
      int count = 0;
      for (const Neighbor& nb : neighbors) {
        if (nb.first == static_cast<size_t>(i)) continue;
        if (count == params.k) break;
        sum += std::sqrt(nb.second);
        ++count;
      }
      per_point[i] = count ? sum / count : 0.0;
    }
  }
  // The band about the median that counts (see the header); where over half the points coincide
  // with 6 others the median is 0, and every point counts.
  std::vector<double> sorted = per_point;
  const auto middle = sorted.begin() + n / 2;
  std::nth_element(sorted.begin(), middle, sorted.end());
  const double median = *middle;
  const double low = median > 0 ? median / params.band : 0;
  const double high = median > 0 ? median * params.band : std::numeric_limits<double>::infinity();
  // Summed in index order so that the result does not depend on the thread count.
  double total = 0;
  long counted = 0;
  if (typical) typical->assign(per_point.size(), 0);
  for (size_t i = 0; i < per_point.size(); ++i)
    if (per_point[i] >= low && per_point[i] <= high) {
      total += per_point[i];
      ++counted;
      if (typical) (*typical)[i] = 1;
    }
  const double r_avg = counted ? total / static_cast<double>(counted) : 0;
  if (!(r_avg > 0)) throw Error("all points of the cloud coincide; r_avg is 0");
  return r_avg;
}

double compute_average_spacing(const Points& points, const AverageSpacingParams& params) {
  const KdTree tree(points);
  return compute_average_spacing(points, tree, params);
}

}  // namespace dfnf
