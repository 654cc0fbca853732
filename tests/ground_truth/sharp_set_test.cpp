#include "ground_truth/sharp_set.h"

#include <catch2/catch.hpp>

#include "fixtures.h"
#include "geometry/kd_tree.h"
#include "geometry/weld_vertices.h"
#include "io/read_mesh.h"

using namespace dfnf;

TEST_CASE("a cube's sharp set is its 8 corners and 12 edges", "[ground_truth]") {
  const TriangleMesh cube = test::make_cube();
  const SharpFeatures features = detect_sharp_features(cube);
  CHECK(features.vertices.size() == 8);
  REQUIRE(features.edges.size() == 12);  // the 6 face diagonals are flat, not sharp
  for (const auto& e : features.edges) {
    const Vec3 d = cube.vertices[e[1]] - cube.vertices[e[0]];
    CHECK(d.norm() == Approx(2.0));  // a cube edge, not a diagonal
  }
  const double spacing = 0.05;
  const Points psi = sample_sharp_set(cube, features, spacing);
  const KdTree tree(psi);
  // Every point of every edge is within spacing/2 of Ψ, and Ψ lies on the edges.
  for (const auto& e : features.edges)
    for (int s = 0; s <= 100; ++s) {
      const Vec3 q = cube.vertices[e[0]] + (cube.vertices[e[1]] - cube.vertices[e[0]]) * (s / 100.0);
      double d2 = 0;
      tree.nearest(q, &d2);
      CHECK(std::sqrt(d2) <= spacing / 2 + 1e-12);
    }
  for (const Vec3& p : psi) {
    int on_border = 0;
    for (int k = 0; k < 3; ++k) on_border += std::abs(std::abs(p[k]) - 1.0) < 1e-12;
    CHECK(on_border >= 2);
  }
}

TEST_CASE("smooth and flat shapes have no sharp set", "[ground_truth]") {
  CHECK(detect_sharp_features(test::make_icosphere(3)).vertices.empty());
  CHECK(detect_sharp_features(test::make_icosphere(3)).edges.empty());
  const SharpFeatures square = detect_sharp_features(test::make_square());
  CHECK(square.vertices.empty());
  CHECK(square.edges.empty());  // boundary edges are not creases
}

TEST_CASE("the octahedron's sharp set is its 6 corners and 12 edges", "[ground_truth][data]") {
  const SharpFeatures f = detect_sharp_features(read_mesh(test::real_mesh_path("octahedron")));
  CHECK(f.vertices.size() == 6);
  CHECK(f.edges.size() == 12);
}

TEST_CASE("a polygon-soup mesh gets its sharp set once welded", "[ground_truth][data]") {
  TriangleMesh soup;
  const TriangleMesh cube = test::make_cube();
  for (const auto& f : cube.faces) {  // every face with its own copies of its corners
    const int base = static_cast<int>(soup.vertices.size());
    for (int c = 0; c < 3; ++c) soup.vertices.push_back(cube.vertices[f[c]]);
    soup.faces.push_back({base, base + 1, base + 2});
  }
  CHECK(detect_sharp_features(soup).edges.empty());
  CHECK(weld_coincident_vertices(soup) == 36 - 8);
  CHECK(soup.faces.size() == 12);
  CHECK(detect_sharp_features(soup).edges.size() == 12);
  TriangleMesh boeing = read_mesh(test::real_mesh_path("boeing"));
  CHECK(weld_coincident_vertices(boeing) > 1000);
  CHECK(detect_sharp_features(boeing).edges.size() > 100);
}
