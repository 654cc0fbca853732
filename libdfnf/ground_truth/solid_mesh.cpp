// Shared pieces of the procedural shape generators (ground_truth/solid_mesh.h).
#include "ground_truth/solid_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "core/error.h"

namespace dfnf {

namespace PMP = CGAL::Polygon_mesh_processing;
using Inexact = CGAL::Exact_predicates_inexact_constructions_kernel;
using InexactMesh = CGAL::Surface_mesh<Inexact::Point_3>;

Vec3 PortableRandom::direction() {
  const double z = uniform(-1, 1), a = uniform(0, 2 * 3.14159265358979323846), r = std::sqrt(1 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

uint64_t mix_seed(uint64_t seed, int attempt) {
  uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(attempt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

TriangleMesh sort_canonically(const TriangleMesh& m) {
  std::vector<int> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  });
  std::vector<int> rank(order.size());
  TriangleMesh out;
  for (size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<int>(i);
    out.vertices.push_back(m.vertices[order[i]]);
  }
  for (auto f : m.faces) {
    for (int& v : f) v = rank[v];
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    out.faces.push_back(f);
  }
  std::sort(out.faces.begin(), out.faces.end());
  return out;
}

TriangleMesh normalize_canonically(TriangleMesh m) {
  Vec3 lo = m.vertices[0], hi = m.vertices[0];
  for (const Vec3& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec3 centre = (lo + hi) / 2;
  const double scale = 1 / (hi - lo).norm();
  for (Vec3& v : m.vertices) v = (v - centre) * scale;
  return sort_canonically(m);
}

double signed_volume(const TriangleMesh& m) {
  double six_v = 0;
  for (const auto& f : m.faces) six_v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]]));
  return six_v / 6;
}

std::string find_solid_defect(const TriangleMesh& m, double min_face_height) {
  const size_t n = m.vertices.size();
  for (size_t i = 1; i < n; ++i)
    if (m.vertices[i] == m.vertices[i - 1]) return "two vertices rounded to one point";
  for (const auto& f : m.faces) {
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if ((b - a).cross(c - a).norm() < min_face_height * longest) return "a near-degenerate triangle";
  }
  // Every directed edge once, its twin once: closed, edge-manifold, consistently oriented.
  std::unordered_map<uint64_t, int> third;  // (u -> v) -> the face's third vertex
  auto key = [n](int u, int v) { return static_cast<uint64_t>(u) * n + static_cast<uint64_t>(v); };
  for (const auto& f : m.faces)
    for (int c = 0; c < 3; ++c)
      if (!third.emplace(key(f[c], f[(c + 1) % 3]), f[(c + 2) % 3]).second) return "an edge used twice one way";
  for (const auto& [k, w] : third)
    if (!third.count(key(static_cast<int>(k % n), static_cast<int>(k / n)))) return "a border edge";
  // Vertex-manifold: the faces around each vertex form one fan.
  std::vector<int> degree(n, 0), start(n, -1);
  for (const auto& f : m.faces)
    for (int c = 0; c < 3; ++c) ++degree[f[c]], start[f[c]] = f[(c + 1) % 3];
  for (size_t v = 0; v < n; ++v) {
    if (degree[v] == 0) return "an unused vertex";
    int steps = 0;
    const int iv = static_cast<int>(v);
    for (int a = start[v];;) {
      a = third.at(key(iv, a));
      ++steps;
      if (a == start[v] || steps > degree[v]) break;
    }
    if (steps != degree[v]) return "a pinched vertex";
  }
  // One connected piece.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& f : m.faces) parent[root(f[1])] = root(f[0]), parent[root(f[2])] = root(f[0]);
  for (size_t v = 0; v < n; ++v)
    if (root(static_cast<int>(v)) != root(0)) return "more than one connected piece";
  if (signed_volume(m) <= 0) return "a non-positive volume";
  InexactMesh check;
  for (const Vec3& v : m.vertices) check.add_vertex(Inexact::Point_3(v.x(), v.y(), v.z()));
  for (const auto& f : m.faces)
    check.add_face(InexactMesh::Vertex_index(f[0]), InexactMesh::Vertex_index(f[1]), InexactMesh::Vertex_index(f[2]));
  if (PMP::does_self_intersect(check)) return "a self-intersection";
  return "";
}

void redraw_until_valid(const char* generator, const char* params_name, uint64_t seed, int max_attempts,
                        const std::function<bool(uint64_t draw_seed, int attempt, std::string* why)>& draw) {
  std::string why;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    if (draw(attempt == 0 ? seed : mix_seed(seed, attempt), attempt, &why)) return;
    spdlog::debug("{}: seed {} draw {} redrawn: {}", generator, seed, attempt, why);
  }
  throw Error(fmt::format("{}: seed {} failed all {} draws (last: {}); raise {}::max_attempts", generator, seed,
                          max_attempts, why, params_name));
}

}  // namespace dfnf
