#include "geometry/average_spacing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/exact_sum.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

std::vector<double> point_spacings(const Points& points, const KdTree& tree, int k, const std::vector<size_t>* rows,
                                   int threads, std::vector<double>* reaches) {
  const long n = static_cast<long>(rows ? rows->size() : points.size());
  std::vector<double> per_point(static_cast<size_t>(n));
  if (reaches) reaches->assign(static_cast<size_t>(n), 0.0);
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> neighbors;
#pragma omp for schedule(static)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
      tree.knn_search(points[i], static_cast<size_t>(k) + 1, neighbors);  // +1: the point itself
      double sum = 0;
      int count = 0;
      for (const Neighbor& nb : neighbors) {
        if (nb.first == i) continue;
        if (count == k) break;
        sum += std::sqrt(nb.second);
        ++count;
      }
      if (reaches)
        (*reaches)[static_cast<size_t>(r)] =
            neighbors.size() > static_cast<size_t>(k) ? std::sqrt(neighbors.back().second) : std::numeric_limits<double>::infinity();
      per_point[static_cast<size_t>(r)] = count ? sum / count : 0.0;
    }
  }
  return per_point;
}

SpacingBand spacing_band(double median, double band) {
  if (median > 0) return {median / band, median * band};
  return {0, std::numeric_limits<double>::infinity()};
}

double compute_average_spacing(const Points& points, const KdTree& tree, const AverageSpacingParams& params,
                               std::vector<uint8_t>* typical) {
  const long n = static_cast<long>(points.size());
  if (params.k < 1) throw Error("average spacing: k must be at least 1");
  if (!(params.band >= 1)) throw Error("average spacing: band must be at least 1");
  if (n <= params.k)
    throw Error("the cloud has " + std::to_string(n) + " points; computing r_avg needs more than k = " +
                std::to_string(params.k));
  const std::vector<double> per_point = point_spacings(points, tree, params.k, nullptr, params.threads);
  // The band about the median that counts (see the header).
  std::vector<double> sorted = per_point;
  const auto middle = sorted.begin() + n / 2;
  std::nth_element(sorted.begin(), middle, sorted.end());
  const SpacingBand band = spacing_band(*middle, params.band);
  // An exact sum: the same bits whatever the order or the split (core/exact_sum.h).
  ExactSum total;
  long counted = 0;
  if (typical) typical->assign(per_point.size(), 0);
  for (size_t i = 0; i < per_point.size(); ++i)
    if (band.holds(per_point[i])) {
      total.add(per_point[i]);
      ++counted;
      if (typical) (*typical)[i] = 1;
    }
  const double r_avg = counted ? total.value() / static_cast<double>(counted) : 0;
  if (!(r_avg > 0)) throw Error("all points of the cloud coincide; r_avg is 0");
  return r_avg;
}

double compute_average_spacing(const Points& points, const AverageSpacingParams& params) {
  const KdTree tree(points);
  return compute_average_spacing(points, tree, params);
}

}  // namespace dfnf
