#pragma once
/// \file
/// A 3-D kd-tree over a point set (nanoflann behind a pointer, so that its header stays out of
/// every other translation unit). Queries are const and safe to run from many threads.
#include <memory>
#include <utility>
#include <vector>

#include "core/types.h"

namespace dfnf {

/// (point index, squared distance)
using Neighbor = std::pair<size_t, double>;

class KdTree {
 public:
  /// Builds the tree. `points` must outlive the tree and stay unchanged.
  explicit KdTree(const Points& points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  /// All points with distance < `radius` from `query`, by ascending index. Clears `out` first.
  /// The order, like every answer here, does not depend on the tree's shape: a tree over a
  /// subset, indexed in the same order, sums a neighbourhood in the same order, to the bit.
  void radius_search(const Vec3& query, double radius, std::vector<Neighbor>& out) const;
  /// The `k` nearest points (fewer if the set is smaller), nearest first, ties by ascending
  /// index. Clears `out` first.
  void knn_search(const Vec3& query, size_t k, std::vector<Neighbor>& out) const;
  /// Index of the nearest point; its squared distance into `distance2` when given.
  size_t nearest(const Vec3& query, double* distance2 = nullptr) const;

  size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dfnf
