#include "ground_truth/sharp_set.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "geometry/mesh_normals.h"

namespace dfnf {

namespace {

constexpr double kPi = 3.14159265358979323846;

// True when `normal` is more than the threshold away from any of `faces`' normals.
bool exceeds(const Vec3& normal, const std::vector<int>& faces, const Normals& face_normals, double cos_threshold) {
  if (normal.squaredNorm() == 0) return false;
  for (int f : faces)
    if (face_normals[f].squaredNorm() > 0 && normal.dot(face_normals[f]) < cos_threshold) return true;
  return false;
}

}  // namespace

SharpFeatures detect_sharp_features(const TriangleMesh& mesh, const SharpSetParams& params) {
  const double cos_threshold = std::cos(params.angle_deg * kPi / 180.0);
  const Normals face_normals = compute_face_normals(mesh);
  const Normals vertex_normals = compute_thuermer_normals(mesh, face_normals);

  std::vector<std::vector<int>> vertex_faces(mesh.vertices.size());
  std::map<std::array<int, 2>, std::vector<int>> edge_faces;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    for (int c = 0; c < 3; ++c) {
      vertex_faces[t[c]].push_back(static_cast<int>(f));
      const int a = t[c], b = t[(c + 1) % 3];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(f));
    }
  }

  SharpFeatures features;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (exceeds(vertex_normals[v], vertex_faces[v], face_normals, cos_threshold)) features.vertices.push_back(static_cast<int>(v));
  for (const auto& [edge, faces] : edge_faces) {
    if (faces.size() < 2) continue;  // boundary edge
    Vec3 mean = Vec3::Zero();
    for (int f : faces) mean += face_normals[f];
    if (mean.norm() > 1e-12) mean.normalize();
    else mean = Vec3::Zero();  // opposite faces (a fold): maximally sharp
    if (mean.squaredNorm() == 0 || exceeds(mean, faces, face_normals, cos_threshold)) features.edges.push_back(edge);
  }
  return features;
}

Points sample_sharp_set(const TriangleMesh& mesh, const SharpFeatures& features, double spacing) {
  if (!(spacing > 0)) throw Error("sharp set: the edge sampling spacing must be positive");
  Points psi;
  for (int v : features.vertices) psi.push_back(mesh.vertices[v]);
  for (const auto& e : features.edges) {
    const Vec3& a = mesh.vertices[e[0]];
    const Vec3& b = mesh.vertices[e[1]];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int s = 0; s <= steps; ++s) psi.push_back(a + (b - a) * (static_cast<double>(s) / steps));
  }
  return psi;
}

}  // namespace dfnf
