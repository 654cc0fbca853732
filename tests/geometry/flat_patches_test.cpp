#include "geometry/flat_patches.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/error.h"
#include "fixtures.h"
#include "geometry/kd_tree.h"
#include "ground_truth/sample_mesh.h"

using namespace dfnf;

TEST_CASE("a patch's thickness is the noise on a plane and more across an edge", "[geometry]") {
  // The unit square [-½, ½]² in z = 0 with noise σ along z, and the same square folded by 90°
  // along x = 0.
  const Points square = sample_mesh_by_area(test::make_square(0.5), {8000, 1}).points;
  std::mt19937_64 rng(5);
  const double sigma = 0.004;
  std::normal_distribution<double> gauss(0, sigma);
  Points plane = square, folded = square;
  for (size_t i = 0; i < square.size(); ++i) {
    const double noise = gauss(rng);
    plane[i].z() = noise;
    folded[i] = square[i].x() > 0 ? Vec3(noise, square[i].y(), square[i].x())  // the second face, upright
                                  : Vec3(square[i].x(), square[i].y(), noise);
  }
  const double radius = 0.05;
  const KdTree plane_tree(plane), folded_tree(folded);
  std::vector<double> thickness;
  Normals normals;
  patch_thickness(plane, plane_tree, radius, 10, nullptr, 1, thickness, normals);
  const size_t centre = plane_tree.nearest(Vec3(-0.25, 0, 0));
  CHECK(thickness[centre] == Approx(sigma).epsilon(0.3));
  CHECK(std::abs(normals[centre].z()) > 0.99);
  CHECK(median_thickness(thickness) == Approx(sigma).epsilon(0.1));

  std::vector<double> fold;
  Normals fold_normals;
  patch_thickness(folded, folded_tree, radius, 10, nullptr, 1, fold, fold_normals);
  const size_t on_edge = folded_tree.nearest(Vec3(0, 0, 0));
  const size_t far_from_edge = folded_tree.nearest(Vec3(-0.25, 0, 0));
  CHECK(fold[on_edge] > 1.5 * sigma);  // two faces in one patch: √(σ² + (0.14 r)²) for a 90° fold
  CHECK(fold[far_from_edge] == Approx(sigma).epsilon(0.3));  // the edge beyond the patch

  // Rows only: the others keep their entries; a patch of too few points is NaN, never flat.
  std::vector<double> some(plane.size(), -1.0);
  Normals some_normals(plane.size(), Vec3::Zero());
  const std::vector<size_t> rows{centre};
  patch_thickness(plane, plane_tree, radius, 10, &rows, 1, some, some_normals);
  CHECK(some[centre] == thickness[centre]);
  CHECK(some[(centre + 1) % plane.size()] == -1.0);
  patch_thickness(plane, plane_tree, 1e-9, 10, &rows, 1, some, some_normals);
  CHECK(std::isnan(some[centre]));
  CHECK(median_thickness({std::nan(""), 3.0, 1.0, 2.0}) == 2.0);
  CHECK(median_thickness({}) == 0.0);
  CHECK_THROWS_AS(patch_thickness(plane, plane_tree, 0.0, 10, nullptr, 1, some, some_normals), Error);
}
