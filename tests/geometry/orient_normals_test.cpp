#include "geometry/orient_normals.h"

#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

// A sphere's samples with randomly flipped (unoriented) normals.
SurfaceSamples scrambled_sphere(Normals& scrambled) {
  SurfaceSamples s = sample_mesh_by_area(test::make_icosphere(3), {3000, 2});
  std::mt19937_64 rng(3);
  scrambled = s.normals;
  for (Vec3& n : scrambled)
    if (rng() & 1) n = -n;
  return s;
}

}  // namespace

TEST_CASE("MST orientation makes a sphere's normals consistent, keeping the order", "[geometry]") {
  Normals normals;
  const SurfaceSamples s = scrambled_sphere(normals);
  const size_t left = orient_normals(s.points, normals, {"mst", 18});
  CHECK(left == 0);
  size_t outward = 0;
  for (size_t i = 0; i < normals.size(); ++i) {
    REQUIRE(std::abs(std::abs(normals[i].dot(s.normals[i])) - 1.0) < 1e-9);  // same line, same point
    outward += normals[i].dot(s.points[i]) > 0;
  }
  CHECK(outward == normals.size());  // seeded at the top, turned to +z: outward everywhere
}

TEST_CASE("MST orientation of a cloud with fewer points than neighbours joins them all", "[geometry]") {
  // Five points of a small cap of the unit sphere, normals flipped at random: with k = 18 the
  // graph is the complete one, and every normal comes out pointing away from the centre.
  const Points points{{0, 0, 1}, {0.1, 0, 0.995}, {-0.1, 0, 0.995}, {0, 0.1, 0.995}, {0, -0.1, 0.995}};
  Normals normals;
  for (size_t i = 0; i < points.size(); ++i) normals.push_back((i % 2 ? -1.0 : 1.0) * points[i].normalized());
  CHECK(orient_normals(points, normals, {"mst", 18}) == 0);
  for (size_t i = 0; i < points.size(); ++i) CHECK(normals[i].dot(points[i]) > 0.99);
  Points one{{0, 0, 1}};
  Normals down{{0, 0, -1}};
  CHECK(orient_normals(one, down, {"mst", 18}) == 0);  // nothing to join; the sign stays
}

TEST_CASE("MST orientation orients every piece of a cloud in two pieces", "[geometry]") {
  Normals first, second;
  const SurfaceSamples a = scrambled_sphere(first);
  const SurfaceSamples b = scrambled_sphere(second);
  Points points = a.points;
  Normals normals = first;
  for (size_t i = 0; i < b.points.size(); ++i) {
    points.push_back(b.points[i] + Vec3(10, 0, -5));  // far apart and lower: the second tree's
    normals.push_back(second[i]);
  }
  const size_t left = orient_normals(points, normals, {"mst", 18});
  CHECK(left == 0);
  size_t outward = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3 centre = i < a.points.size() ? Vec3::Zero() : Vec3(10, 0, -5);
    outward += normals[i].dot(points[i] - centre) > 0;
  }
  CHECK(outward == points.size());
}

TEST_CASE("viewpoint orientation turns every normal toward the viewpoint", "[geometry]") {
  Normals normals;
  const SurfaceSamples s = scrambled_sphere(normals);
  orient_normals(s.points, normals, {"viewpoint:0,0,0"});
  for (size_t i = 0; i < normals.size(); ++i) CHECK(normals[i].dot(-s.points[i]) >= 0);
}

TEST_CASE("a malformed orientation is a clear error before any work", "[geometry][errors]") {
  REQUIRE_THROWS_WITH(check_orient_method("viewpoint:1,2"), Contains("viewpoint:x,y,z"));
  REQUIRE_THROWS_WITH(check_orient_method("poisson"), Contains("unknown method 'poisson'"));
  CHECK_NOTHROW(check_orient_method("mst"));
  CHECK_NOTHROW(check_orient_method("none"));
  CHECK_NOTHROW(check_orient_method("viewpoint:0,0,10"));
}
