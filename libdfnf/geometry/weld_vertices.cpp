#include "geometry/weld_vertices.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace dfnf {

size_t weld_coincident_vertices(TriangleMesh& mesh) {
  const size_t n = mesh.vertices.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const Vec3& p = mesh.vertices[a];
    const Vec3& q = mesh.vertices[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> representative(n);
  for (size_t k = 0; k < n; ++k) {
    const int v = order[k];
    const bool same = k > 0 && mesh.vertices[order[k - 1]] == mesh.vertices[v];
    representative[v] = same ? representative[order[k - 1]] : v;
  }
  // Compact, keeping the first occurrence's position in the original order.
  std::vector<int> new_index(n, -1);
  Points kept;
  for (size_t v = 0; v < n; ++v)
    if (representative[v] == static_cast<int>(v)) {
      new_index[v] = static_cast<int>(kept.size());
      kept.push_back(mesh.vertices[v]);
    }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(mesh.faces.size());
  for (const auto& f : mesh.faces) {
    const std::array<int, 3> g = {new_index[representative[f[0]]], new_index[representative[f[1]]],
                                  new_index[representative[f[2]]]};
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) faces.push_back(g);
  }
  const size_t removed = n - kept.size();
  mesh.vertices = std::move(kept);
  mesh.faces = std::move(faces);
  return removed;
}

}  // namespace dfnf
