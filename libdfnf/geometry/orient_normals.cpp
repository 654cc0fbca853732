// CGAL's MST orientation lives in this translation unit alone (about 30 s to compile).
#include "geometry/orient_normals.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <tuple>

#include "core/error.h"

namespace dfnf {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Item = std::tuple<Kernel::Point_3, Kernel::Vector_3, size_t>;
constexpr int kMaxPieces = 64;

// One call of CGAL's MST orientation over `items`; the ones it could not reach (another
// connected component of the neighbour graph) are moved to the end, from `unoriented` on.
std::vector<Item>::iterator orient_component(std::vector<Item>& items, std::vector<Item>::iterator first, int k) {
  std::vector<Item> part(first, items.end());
  const auto left = CGAL::mst_orient_normals(part, static_cast<unsigned>(k),
                                             CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Item>())
                                                 .normal_map(CGAL::Nth_of_tuple_property_map<1, Item>()));
  const auto reached = std::distance(part.begin(), left);
  std::copy(part.begin(), part.end(), first);
  return first + reached;
}

size_t orient_mst(const Points& points, Normals& normals, int k) {
  // A cloud of k points or fewer: the graph joins every point to every other.
  if (points.size() < 2) return 0;
  k = std::min<int>(k, static_cast<int>(points.size()) - 1);
  std::vector<Item> items(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    items[i] = Item(Kernel::Point_3(points[i].x(), points[i].y(), points[i].z()),
                    Kernel::Vector_3(normals[i].x(), normals[i].y(), normals[i].z()), i);
  // A scan in several pieces has a neighbour graph in several components, and one MST reaches
  // only the seed's: each remaining component gets its own tree, seeded at its highest point.
  // The index travels with each item, so the output order is the input's.
  // At most kMaxPieces trees, so that a cloud of scattered specks costs no more than that.
  auto unoriented = items.begin();
  for (int piece = 0; piece < kMaxPieces && std::distance(unoriented, items.end()) > k; ++piece) {
    const auto next = orient_component(items, unoriented, k);
    if (next == unoriented) break;
    unoriented = next;
  }
  for (const Item& item : items) {
    const Kernel::Vector_3& n = std::get<1>(item);
    normals[std::get<2>(item)] = Vec3(n.x(), n.y(), n.z());
  }
  return static_cast<size_t>(std::distance(unoriented, items.end()));
}

}  // namespace

void check_orient_method(const std::string& method) {
  if (method == "mst") return;
  Normals none;
  orient_normals({}, none, {method});
}

size_t orient_normals(const Points& points, Normals& normals, const OrientParams& params) {
  if (normals.size() != points.size()) throw Error("orient: one normal per point is needed");
  if (params.method == "none") return 0;
  if (params.method == "mst") return orient_mst(points, normals, params.k);
  if (params.method.rfind("viewpoint:", 0) == 0) {
    std::stringstream s(params.method.substr(10));
    Vec3 view;
    char c1 = 0, c2 = 0;
    if (!(s >> view.x() >> c1 >> view.y() >> c2 >> view.z()) || c1 != ',' || c2 != ',' || !view.allFinite())
      throw Error("orient: '" + params.method + "' is not viewpoint:x,y,z");
    for (size_t i = 0; i < points.size(); ++i)
      if (normals[i].dot(view - points[i]) < 0) normals[i] = -normals[i];
    return 0;
  }
  throw Error("orient: unknown method '" + params.method + "' (none, mst or viewpoint:x,y,z)");
}

}  // namespace dfnf
