#include "geometry/kd_tree.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace dfnf {

namespace {

struct PointsAdaptor {
  const Points& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>, PointsAdaptor, 3, size_t>;

}  // namespace

struct KdTree::Impl {
  explicit Impl(const Points& points) : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    tree.buildIndex();
  }
  PointsAdaptor adaptor;
  Tree tree;
};

KdTree::KdTree(const Points& points) {
  if (points.empty()) throw Error("cannot build a kd-tree over an empty point set");
  impl_ = std::make_unique<Impl>(points);
}

KdTree::~KdTree() = default;

size_t KdTree::size() const { return impl_->adaptor.points.size(); }

void KdTree::radius_search(const Vec3& query, double radius, std::vector<Neighbor>& out) const {
  out.clear();
  nanoflann::SearchParams params(32, 0.0f, /*sorted=*/false);
  impl_->tree.radiusSearch(query.data(), radius * radius, out, params);
  std::sort(out.begin(), out.end(), [](const Neighbor& a, const Neighbor& b) { return a.first < b.first; });
}

void KdTree::knn_search(const Vec3& query, size_t k, std::vector<Neighbor>& out) const {
  k = std::min(k, size());
  // One more than asked: nanoflann keeps a point only if it is strictly nearer than the worst
  // kept, so which of several points tied at the k-th distance it keeps depends on the tree's
  // shape. A tie shows as the (k+1)-th at the k-th's distance; then every point at that
  // distance is fetched, and the ties go by index.
  const size_t asked = std::min(k + 1, size());
  std::vector<size_t> indices(asked);
  std::vector<double> distances(asked);
  const size_t found = impl_->tree.knnSearch(query.data(), asked, indices.data(), distances.data());
  out.resize(found);
  for (size_t i = 0; i < found; ++i) out[i] = {indices[i], distances[i]};
  const auto by_distance = [](const Neighbor& a, const Neighbor& b) {
    return a.second < b.second || (a.second == b.second && a.first < b.first);
  };
  std::sort(out.begin(), out.end(), by_distance);
  if (k > 0 && found > k && out[k - 1].second == out[k].second) {
    nanoflann::SearchParams params(32, 0.0f, /*sorted=*/false);
    impl_->tree.radiusSearch(query.data(), std::nextafter(out[k - 1].second, std::numeric_limits<double>::infinity()), out,
                             params);
    std::sort(out.begin(), out.end(), by_distance);
  }
  if (out.size() > k) out.resize(k);
}

size_t KdTree::nearest(const Vec3& query, double* distance2) const {
  size_t index = 0;
  double d2 = 0;
  impl_->tree.knnSearch(query.data(), 1, &index, &d2);
  if (distance2) *distance2 = d2;
  return index;
}

}  // namespace dfnf
