#include "filter/statistical_outliers.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

namespace {

double median(std::vector<double> values) {
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  return values[mid];
}

}  // namespace

std::vector<uint8_t> flag_statistical_outliers(const Points& points, const OutlierParams& params) {
  if (params.k < 1 || points.size() <= static_cast<size_t>(params.k))
    throw Error("outliers: " + std::to_string(points.size()) + " points are too few for k = " + std::to_string(params.k));
  const KdTree tree(points);
  const long n = static_cast<long>(points.size());
  std::vector<double> spread(points.size());
#pragma omp parallel num_threads(resolve_threads(params.threads))
  {
    std::vector<Neighbor> found;
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i) {
      tree.knn_search(points[i], static_cast<size_t>(params.k) + 1, found);
      double sum = 0;
      int count = 0;
      for (const Neighbor& nb : found)
        if (nb.first != static_cast<size_t>(i)) {
          sum += std::sqrt(nb.second);
          ++count;
        }
      spread[i] = count ? sum / count : 0.0;
    }
  }
  const double mid = median(spread);
  std::vector<double> deviation(spread.size());
  for (size_t i = 0; i < spread.size(); ++i) deviation[i] = std::abs(spread[i] - mid);
  const double mad = median(deviation);
  const double cut = mid + params.threshold * std::max(mad, 1e-12 * std::max(mid, 1.0));
  std::vector<uint8_t> outlier(points.size());
  for (size_t i = 0; i < spread.size(); ++i) outlier[i] = spread[i] > cut;
  return outlier;
}

}  // namespace dfnf
