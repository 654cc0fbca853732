#pragma once
// Analytic shapes and helpers shared by the tests.
#include <filesystem>
#include <string>

#include "core/triangle_mesh.h"

namespace dfnf::test {

/// The axis-aligned square [-s, s]² at z = 0, as 2 triangles.
TriangleMesh make_square(double s = 1.0);
/// The cube [-s, s]³, 12 triangles, outward normals.
TriangleMesh make_cube(double s = 1.0);
/// A closed cylinder of `radius` and height 2·half_height along z, its side a `segments`-gon
/// (fan-triangulated caps), outward normals.
TriangleMesh make_cylinder(int segments = 48, double radius = 1.0, double half_height = 1.0);
/// A wedge: the prism over the triangle with apex (0, 0) and legs of `length` at ±apex_deg/2
/// about the x axis, extruded over z ∈ [−length/2, length/2]; outward normals. Its apex edge
/// lies on the z axis, between faces whose normals are 180° − apex_deg apart.
TriangleMesh make_wedge(double apex_deg, double length = 1.0);
/// A unit icosphere with `subdivisions` rounds of 4-to-1 splits (3: 1280 faces).
TriangleMesh make_icosphere(int subdivisions = 3, double radius = 1.0);

/// A fresh, empty folder under the system temp dir, removed when the object dies.
struct TempDir {
  TempDir();
  ~TempDir();
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

/// Writes `text` to `path` as is.
void write_text(const std::string& path, const std::string& text);

/// Builds a small real dataset (tetrahedron and dragknob, `points` samples, 1 % noise) into
/// `folder` and returns its manifest path.
std::string build_tiny_dataset(const std::string& folder, size_t points = 3000);

/// The libcgal-demo mesh folder (datasets/get_meshes.sh); a test that needs it fails with a
/// message saying how to get it.
std::string real_mesh_path(const std::string& name);

}  // namespace dfnf::test
