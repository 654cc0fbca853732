#pragma once
/// \file
/// A mesh's non-degenerate triangles in CGAL's AABB tree (Simple_cartesian<double>), for
/// distance queries and ray shooting. Header-only, and heavy: include it only from the
/// translation units that query it (metrics/surface_distance.cpp, ground_truth/virtual_scan.cpp),
/// each of which links CGAL.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/triangle_mesh.h"

namespace dfnf {

class TriangleTree {
 public:
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  /// Throws dfnf::Error, naming `task`, when the mesh has no non-degenerate triangle. With
  /// `distance_queries`, their acceleration is built here, so that those queries are read-only
  /// (thread-safe); ray shooting needs none.
  TriangleTree(const TriangleMesh& mesh, const std::string& task, bool distance_queries) {
    triangles_.reserve(mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
      const auto& face = mesh.faces[f];
      const Kernel::Triangle_3 t(point(mesh.vertices[face[0]]), point(mesh.vertices[face[1]]), point(mesh.vertices[face[2]]));
      if (t.is_degenerate()) continue;
      triangles_.push_back(t);
      faces_.push_back(static_cast<int>(f));
    }
    if (triangles_.empty()) throw Error(task + ": the mesh has no non-degenerate triangle");
    tree_.insert(triangles_.cbegin(), triangles_.cend());
    tree_.build();
    if (distance_queries) tree_.accelerate_distance_queries();
  }
  TriangleTree(const TriangleTree&) = delete;
  TriangleTree& operator=(const TriangleTree&) = delete;

  const Tree& tree() const { return tree_; }
  /// The mesh face of a primitive that a query returned.
  int face_of(Triangles::const_iterator primitive) const { return faces_[static_cast<size_t>(primitive - triangles_.cbegin())]; }
  static Kernel::Point_3 point(const Vec3& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); }

 private:
  Triangles triangles_;
  std::vector<int> faces_;  // the mesh face of each triangle
  Tree tree_;
};

}  // namespace dfnf
