#include "ground_truth/resolved_creases.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "geometry/weld_vertices.h"
#include "io/read_mesh.h"

using namespace dfnf;

namespace {

struct Tested {
  SharpFeatures mesh_level, resolved;
};

// The mesh-level sharp set, and what the crease test keeps at 3 × the spacing of `samples` samples.
Tested test_creases(const TriangleMesh& mesh, size_t samples) {
  const SurfaceSamples clean = sample_mesh_by_area(mesh, {samples, 3});
  const KdTree tree(clean.points);
  const double spacing = compute_average_spacing(clean.points, tree);
  Tested t;
  t.mesh_level = detect_sharp_features(mesh);
  t.resolved = keep_resolved_creases(mesh, t.mesh_level, clean, tree, {3 * spacing, 5 * spacing, 18.0});
  return t;
}

}  // namespace

TEST_CASE("a finely and a coarsely triangulated sphere have no creases", "[ground_truth]") {
  const Tested fine = test_creases(test::make_icosphere(4), 20000);
  CHECK(fine.resolved.vertices.empty());
  CHECK(fine.resolved.edges.empty());
  // 80 facets: every vertex's Thürmer normal is over 18° from its faces' normals, so the
  // mesh-level test marks all 42 vertices; at the sampling's scale there is no crease.
  const Tested coarse = test_creases(test::make_icosphere(1), 20000);
  CHECK(coarse.mesh_level.vertices.size() == 42);
  CHECK(coarse.resolved.vertices.empty());
  CHECK(coarse.resolved.edges.empty());
}

TEST_CASE("a cube keeps all of its edges and corners", "[ground_truth]") {
  const Tested cube = test_creases(test::make_cube(), 20000);
  CHECK(cube.resolved.vertices.size() == 8);
  CHECK(cube.resolved.edges.size() == 12);
  CHECK(cube.resolved.edges == cube.mesh_level.edges);
}

TEST_CASE("a cylinder's creases are its two rims only", "[ground_truth]") {
  const int segments = 48;
  const TriangleMesh cylinder = test::make_cylinder(segments);
  const Tested t = test_creases(cylinder, 20000);
  REQUIRE(t.resolved.edges.size() == 2 * segments);
  for (const auto& e : t.resolved.edges) {
    const Vec3 a = cylinder.vertices[e[0]], b = cylinder.vertices[e[1]];
    CHECK(std::abs(a.z()) == Approx(1.0));
    CHECK(a.z() == b.z());
    CHECK(a.head<2>().norm() == Approx(1.0));  // on the rim, not a cap's spoke
    CHECK(b.head<2>().norm() == Approx(1.0));
  }
  for (int v : t.resolved.vertices) CHECK(cylinder.vertices[v].head<2>().norm() == Approx(1.0));
}

TEST_CASE("the crease test rejects a non-positive radius", "[ground_truth]") {
  const TriangleMesh cube = test::make_cube();
  const SurfaceSamples clean = sample_mesh_by_area(cube, {500, 3});
  const KdTree tree(clean.points);
  CHECK_THROWS_AS(keep_resolved_creases(cube, detect_sharp_features(cube), clean, tree, {0.0, 0.0, 18.0}), Error);
  CHECK_THROWS_AS(keep_resolved_creases(cube, detect_sharp_features(cube), clean, tree, {0.1, -1.0, 18.0}), Error);
}

TEST_CASE("real meshes: armadillo's tessellation is no crease, fandisk keeps its edges", "[ground_truth][real]") {
  auto load = [](const std::string& name) {
    TriangleMesh mesh = read_mesh(test::real_mesh_path(name));
    weld_coincident_vertices(mesh);
    return mesh;
  };
  const Tested armadillo = test_creases(load("armadillo"), 20000);
  const Tested fandisk = test_creases(load("fandisk"), 20000);
  // The mesh-level test marks 1,966 of armadillo's edges and 8,566 of its vertices.
  CHECK(armadillo.mesh_level.edges.size() > 1000);
  CHECK(armadillo.resolved.edges.size() < armadillo.mesh_level.edges.size() / 20);
  CHECK(fandisk.resolved.edges.size() > 0.9 * fandisk.mesh_level.edges.size());
}
