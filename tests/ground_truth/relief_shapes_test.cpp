// The relief shapes of the scan benchmark: smooth (no sharp vertex or edge by the paper's 18°
// test), with relief that a filter could erase, unit diagonal, reproducible.
#include "ground_truth/relief_shapes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "core/error.h"
#include "ground_truth/sharp_set.h"

using namespace dfnf;

namespace {

double signed_volume(const TriangleMesh& m) {
  double six_v = 0;
  for (const auto& f : m.faces) six_v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]]));
  return six_v / 6;
}

// Every directed edge once and its reverse once: closed and consistently oriented.
bool closed_and_oriented(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& f : m.faces)
    for (int c = 0; c < 3; ++c) ++count[{f[c], f[(c + 1) % 3]}];
  for (const auto& [edge, n] : count)
    if (n != 1 || count.count({edge.second, edge.first}) == 0) return false;
  return true;
}

}  // namespace

TEST_CASE("the bumpy sphere is a closed smooth solid with bumps and dents", "[ground_truth][relief]") {
  const TriangleMesh mesh = make_bumpy_sphere();
  CHECK(mesh.faces.size() == 20u * 4096u);
  CHECK(bounding_box_diagonal(mesh.vertices) == Approx(1.0).epsilon(1e-12));
  CHECK(closed_and_oriented(mesh));
  CHECK(signed_volume(mesh) > 0);
  const SharpFeatures sharp = detect_sharp_features(mesh);
  CHECK(sharp.vertices.empty());
  CHECK(sharp.edges.empty());
  double lowest = 1e9, highest = 0;
  for (const Vec3& v : mesh.vertices) {
    lowest = std::min(lowest, v.norm());
    highest = std::max(highest, v.norm());
  }
  CHECK(highest / lowest > 1.02);  // the relief: bumps and dents of up to 2 % of the radius
  CHECK(highest / lowest < 1.10);
  const TriangleMesh again = make_bumpy_sphere();
  CHECK(again.vertices == mesh.vertices);
  BumpySphereParams other;
  other.seed = 2;
  CHECK(make_bumpy_sphere(other).vertices != mesh.vertices);
  other.subdivisions = 9;
  CHECK_THROWS_WITH(make_bumpy_sphere(other), Catch::Contains("subdivisions"));
}

TEST_CASE("the engraved plate is a smooth sheet facing up with grooves in it", "[ground_truth][relief]") {
  const TriangleMesh mesh = make_engraved_plate();
  CHECK(mesh.vertices.size() == 301u * 301u);
  CHECK(bounding_box_diagonal(mesh.vertices) == Approx(1.0).epsilon(1e-12));
  const SharpFeatures sharp = detect_sharp_features(mesh);
  CHECK(sharp.vertices.empty());
  CHECK(sharp.edges.empty());
  // Grooves: against the same plate without them, some vertices sink by most of the depth.
  EngravedPlateParams flat;
  flat.grooves = 0;
  const TriangleMesh smooth = make_engraved_plate(flat);
  double deepest = 0;
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    deepest = std::max(deepest, smooth.vertices[i].z() - mesh.vertices[i].z());
  }
  CHECK(deepest > 0.5 * 0.005 / std::sqrt(2.0));  // the diagonal is about √2 sides
  size_t facing_up = 0;  // counter-clockwise seen from above, and no steep wall
  for (const auto& f : mesh.faces) {
    const Vec3 n = (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    facing_up += n.normalized().z() > 0.5;
  }
  CHECK(facing_up == mesh.faces.size());
  EngravedPlateParams bad;
  bad.groove_width = 0;
  CHECK_THROWS_WITH(make_engraved_plate(bad), Catch::Contains("groove_width"));
}
