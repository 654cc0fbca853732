#include "ground_truth/sample_mesh.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;

TEST_CASE("area sampling is seeded, on the surface, with face normals", "[ground_truth]") {
  const TriangleMesh cube = test::make_cube();
  const SurfaceSamples a = sample_mesh_by_area(cube, {6000, 7});
  const SurfaceSamples b = sample_mesh_by_area(cube, {6000, 7});
  const SurfaceSamples c = sample_mesh_by_area(cube, {6000, 8});
  CHECK(a.points == b.points);
  CHECK(a.points != c.points);
  int per_side[6] = {0, 0, 0, 0, 0, 0};
  for (size_t i = 0; i < a.points.size(); ++i) {
    const Vec3& p = a.points[i];
    const Vec3& n = a.normals[i];
    // On the face its normal names: the coordinate along the normal is ±1.
    CHECK(p.dot(n) == Approx(1.0).margin(1e-12));
    CHECK(p.cwiseAbs().maxCoeff() <= 1.0 + 1e-12);
    ++per_side[a.faces[i] / 2];
  }
  for (int count : per_side) CHECK(count == Approx(1000).margin(120));  // equal areas: 1/6 each
}

TEST_CASE("sampling a mesh without area fails clearly", "[ground_truth][errors]") {
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.faces = {{0, 1, 2}};
  REQUIRE_THROWS_AS(sample_mesh_by_area(flat), Error);
}
