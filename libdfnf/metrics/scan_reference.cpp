#include "metrics/scan_reference.h"

#include <cmath>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"

namespace dfnf {

ScanReference::ScanReference(Points points, Normals normals) : points_(std::move(points)), normals_(std::move(normals)) {
  if (points_.size() != normals_.size())
    throw Error("scan reference: " + std::to_string(points_.size()) + " points but " + std::to_string(normals_.size()) +
                " normals");
  if (points_.size() < 7) throw Error("scan reference: a scan needs at least 7 points");
  tree_ = std::make_unique<KdTree>(points_);
  spacing_ = compute_average_spacing(points_, *tree_);
}

ScanReference::~ScanReference() = default;

std::vector<double> ScanReference::distances(const Points& cloud, int threads) const {
  std::vector<double> out(cloud.size());
  const long n = static_cast<long>(cloud.size());
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
  for (long i = 0; i < n; ++i) {
    const size_t q = tree_->nearest(cloud[i]);
    out[i] = std::abs(normals_[q].dot(cloud[i] - points_[q]));
  }
  return out;
}

double ScanReference::rms_distance(const Points& cloud, int threads) const {
  if (cloud.empty()) return 0;
  double sum = 0;
  for (double d : distances(cloud, threads)) sum += d * d;
  return std::sqrt(sum / cloud.size());
}

}  // namespace dfnf
