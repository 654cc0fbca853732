#pragma once
/// \file
/// Statistical outlier flags (the optional pre-step of dfnf-infer --outliers; the paper names
/// outliers as its limitation). A point is an outlier when its mean distance to its k nearest
/// neighbours exceeds the cloud's median of that distance by more than `threshold` times the
/// median absolute deviation (robust: the outliers themselves do not widen the cut-off).
/// Flagged points are not dropped: filter_point_cloud_excluding() (infer/point_cloud_filter.h)
/// filters the rest, then moves each outlier onto the filtered surface, in place.
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct OutlierParams {
  int k = 8;
  double threshold = 6.0;  ///< in MADs above the median
  int threads = 0;
};

/// N flags, 1 = outlier. Throws dfnf::Error for a cloud of k points or fewer.
std::vector<uint8_t> flag_statistical_outliers(const Points& points, const OutlierParams& params = {});

}  // namespace dfnf
