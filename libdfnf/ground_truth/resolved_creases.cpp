#include "ground_truth/resolved_creases.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "core/error.h"
#include "geometry/kd_tree.h"
#include "geometry/mesh_normals.h"

namespace dfnf {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The unit direction inside face `f`, perpendicular to the edge (a, b), pointing away from it.
Vec3 inward_direction(const TriangleMesh& mesh, int f, int a, int b) {
  const auto& t = mesh.faces[f];
  int c = t[0];
  for (int k = 0; k < 3; ++k)
    if (t[k] != a && t[k] != b) c = t[k];
  const Vec3 edge = (mesh.vertices[b] - mesh.vertices[a]).normalized();
  Vec3 d = mesh.vertices[c] - mesh.vertices[a];
  d -= edge * edge.dot(d);
  return d.norm() > 0 ? Vec3(d.normalized()) : Vec3::Zero();
}

}  // namespace

SharpFeatures keep_resolved_creases(const TriangleMesh& mesh, const SharpFeatures& features, const SurfaceSamples& clean,
                                    const KdTree& clean_tree, const CreaseTestParams& params) {
  const double radius = params.radius;
  if (!(radius > 0)) throw Error("sharp set: the crease test radius must be positive");
  if (!(params.min_curve_length >= 0)) throw Error("sharp set: the minimum feature-curve length must not be negative");
  const double min_jump = 2 * params.angle_deg * kPi / 180.0;
  const Normals face_normals = compute_face_normals(mesh);
  std::map<std::array<int, 2>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.faces[f][c], b = mesh.faces[f][(c + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  auto angle = [](const Vec3& x, const Vec3& y) { return std::acos(std::clamp(x.dot(y), -1.0, 1.0)); };
  auto unit_or = [](const Vec3& sum, const Vec3& fallback) { return sum.norm() > 1e-12 ? Vec3(sum.normalized()) : fallback; };

  SharpFeatures kept;
  std::vector<Neighbor> near;
  std::vector<uint8_t> ends_kept_edge(mesh.vertices.size(), 0);
  for (const auto& e : features.edges) {
    const auto it = edge_faces.find(e);
    bool keep = true;  // not a manifold edge: keep the mesh's verdict
    if (it != edge_faces.end() && it->second.size() == 2) {
      const int f[2] = {it->second[0], it->second[1]};
      const Vec3 a = mesh.vertices[e[0]], b = mesh.vertices[e[1]];
      const Vec3 g = (a + b) / 2, t = (b - a).normalized();
      const Vec3 d[2] = {inward_direction(mesh, f[0], e[0], e[1]), inward_direction(mesh, f[1], e[0], e[1])};
      Vec3 inner[2] = {Vec3::Zero(), Vec3::Zero()}, outer[2] = {Vec3::Zero(), Vec3::Zero()};
      clean_tree.radius_search(g, radius, near);
      for (const Neighbor& nb : near) {
        Vec3 v = clean.points[nb.first] - g;
        v -= t * t.dot(v);
        const int side = v.dot(d[0]) >= v.dot(d[1]) ? 0 : 1;
        (v.dot(d[side]) < radius / 2 ? inner : outer)[side] += clean.normals[nb.first];
      }
      double turn[2];
      Vec3 n_inner[2];
      for (int k = 0; k < 2; ++k) {
        n_inner[k] = unit_or(inner[k], face_normals[f[k]]);
        turn[k] = angle(n_inner[k], unit_or(outer[k], n_inner[k]));
      }
      keep = angle(n_inner[0], n_inner[1]) - std::max(turn[0], turn[1]) > min_jump;
    }
    if (keep) {
      kept.edges.push_back(e);
      ends_kept_edge[e[0]] = ends_kept_edge[e[1]] = 1;
    }
  }
  // Feature curves: connected chains of kept edges; a chain shorter than min_length is dropped.
  const double min_length = params.min_curve_length;
  if (min_length > 0 && !kept.edges.empty()) {
    std::vector<int> parent(mesh.vertices.size());
    for (size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
    std::function<int(int)> root = [&](int v) { return parent[v] == v ? v : parent[v] = root(parent[v]); };
    for (const auto& e : kept.edges) parent[root(e[0])] = root(e[1]);
    std::map<int, double> length;
    for (const auto& e : kept.edges) length[root(e[0])] += (mesh.vertices[e[1]] - mesh.vertices[e[0]]).norm();
    std::vector<std::array<int, 2>> long_edges;
    std::fill(ends_kept_edge.begin(), ends_kept_edge.end(), 0);
    for (const auto& e : kept.edges)
      if (length[root(e[0])] >= min_length) {
        long_edges.push_back(e);
        ends_kept_edge[e[0]] = ends_kept_edge[e[1]] = 1;
      }
    kept.edges = std::move(long_edges);
  }
  for (int v : features.vertices)
    if (ends_kept_edge[v]) kept.vertices.push_back(v);
  return kept;
}

}  // namespace dfnf
