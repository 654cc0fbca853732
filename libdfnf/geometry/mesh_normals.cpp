#include "geometry/mesh_normals.h"

#include <algorithm>
#include <cmath>

namespace dfnf {

Normals compute_face_normals(const TriangleMesh& mesh) {
  Normals normals(mesh.faces.size(), Vec3::Zero());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double len = n.norm();
    if (len > 0) normals[f] = n / len;
  }
  return normals;
}

std::vector<double> compute_face_areas(const TriangleMesh& mesh) {
  std::vector<double> areas(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    areas[f] = 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  }
  return areas;
}

Normals compute_thuermer_normals(const TriangleMesh& mesh, const Normals& face_normals) {
  Normals normals(mesh.vertices.size(), Vec3::Zero());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    for (int c = 0; c < 3; ++c) {
      const Vec3 a = mesh.vertices[t[(c + 1) % 3]] - mesh.vertices[t[c]];
      const Vec3 b = mesh.vertices[t[(c + 2) % 3]] - mesh.vertices[t[c]];
      const double la = a.norm(), lb = b.norm();
      if (la == 0 || lb == 0) continue;
      const double angle = std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
      normals[t[c]] += angle * face_normals[f];
    }
  }
  for (Vec3& n : normals) {
    const double len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
  return normals;
}

}  // namespace dfnf
