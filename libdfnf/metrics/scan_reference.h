#pragma once
/// \file
/// A clean scan as its own reference, for scans that have no mesh (docs/evaluation.md, "Real
/// scans"). The distance of a point to the scan's surface is its distance to the tangent plane
/// of the nearest scan point: |n_q · (p − q)|, with q the clean point nearest to p and n_q its
/// unit normal (the bench uses PCA normals of the clean scan).
///
/// Harm, the figure for filtering a clean scan: the RMS of these distances over the filtered
/// points, divided by the scan's average spacing (geometry/average_spacing.h, k = 6).
#include <memory>
#include <vector>

#include "core/types.h"

namespace dfnf {

class KdTree;

class ScanReference {
 public:
  /// `points` N ≥ 7 and `normals` N unit vectors. Throws dfnf::Error when the sizes differ or
  /// the scan is too small for its spacing.
  ScanReference(Points points, Normals normals);
  ~ScanReference();

  /// Point-to-tangent-plane distance of every point of `cloud`. threads: 0 = all cores.
  std::vector<double> distances(const Points& cloud, int threads = 0) const;
  /// RMS of distances(cloud).
  double rms_distance(const Points& cloud, int threads = 0) const;

  const Points& points() const { return points_; }
  double spacing() const { return spacing_; }  ///< r_avg of the clean scan

 private:
  Points points_;
  Normals normals_;
  std::unique_ptr<KdTree> tree_;
  double spacing_ = 0;
};

}  // namespace dfnf
