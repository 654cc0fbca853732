#include "patch/height_map.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "ground_truth/sample_mesh.h"
#include "io/read_mesh.h"
#include "noise/gaussian_noise.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
struct Cloud {
  explicit Cloud(Points p) : points(std::move(p)), tree(points), r_avg(compute_average_spacing(points, tree)) {}
  Points points;
  KdTree tree;
  double r_avg;
};

std::vector<Index> some_indices(size_t n, size_t count) {
  std::vector<Index> indices;
  for (size_t i = 0; i < count; ++i) indices.push_back(static_cast<Index>((i * 7919) % n));
  return indices;
}
}  // namespace

TEST_CASE("a plane gives all-zero height maps", "[patch]") {
  const Cloud cloud(sample_mesh_by_area(test::make_square(), {5000, 1}).points);
  const HeightMapGenerator maps(cloud.points, cloud.tree, cloud.r_avg);
  const HeightMapBatch batch = maps.compute(some_indices(cloud.points.size(), 64));
  REQUIRE(batch.maps.size() == 64 * 48 * 48);
  for (float h : batch.maps) REQUIRE(std::abs(h) < 1e-6f);
  for (size_t b = 0; b < batch.count(); ++b) {
    CHECK(batch.valid[b]);
    CHECK(std::abs(batch.frames[b].col(2).z()) == Approx(1.0));  // μ3 = the plane normal
  }
}

TEST_CASE("a sphere point's map is the paraboloid h = ρ²/(2R), in units of r", "[patch]") {
  const double R = 1.0;
  const Cloud cloud(sample_mesh_by_area(test::make_icosphere(6, R), {60000, 2}).points);
  const HeightMapGenerator maps(cloud.points, cloud.tree, cloud.r_avg);
  const HeightMapBatch batch = maps.compute({0});
  const double r = maps.radius();
  const int m = 48;
  double worst = 0, sum = 0;
  int cells = 0;
  for (int row = 0; row < m; ++row)
    for (int col = 0; col < m; ++col) {
      const double x = ((col + 0.5) / m * 2 - 1) * r, y = ((row + 0.5) / m * 2 - 1) * r;
      const double rho2 = x * x + y * y;
      if (rho2 > 0.7 * 0.7 * r * r) continue;  // the rim sees fewer points
      const double expected = (R - std::sqrt(R * R - rho2)) / r;
      const double error = std::abs(batch.maps[row * m + col] - expected);
      worst = std::max(worst, error);
      sum += error;
      ++cells;
    }
  const double peak = (R - std::sqrt(R * R - r * r)) / r;
  // Interpolating from sparse filled cells (about 5 % of the grid) costs a few percent of the
  // peak; a wrong frame, scale or interpolation would make errors of the order of the peak.
  CHECK(sum / cells < 0.1 * peak);
  CHECK(worst < 0.3 * peak);
  CHECK(batch.maps[0] == 0.0f);  // the corner is farther than η from any filled cell
}

TEST_CASE("height maps do not change under rotation and uniform scale", "[patch]") {
  const TriangleMesh mesh = read_mesh(test::real_mesh_path("fandisk"));
  const Points base =
      add_gaussian_noise(sample_mesh_by_area(mesh, {20000, 3}).points, 0.01 * bounding_box_diagonal(mesh.vertices), 4);
  const Mat3 R = random_rotation(9);
  const double scale = 37.5;
  Points moved = rotate(base, R);
  for (Vec3& p : moved) p = p * scale + Vec3(1e6, -2e5, 3e4);  // georeferenced-style offset
  const Cloud a(base), b(moved);
  CHECK(b.r_avg == Approx(scale * a.r_avg).epsilon(1e-9));
  const std::vector<Index> indices = some_indices(base.size(), 200);
  const HeightMapBatch ma = HeightMapGenerator(a.points, a.tree, a.r_avg).compute(indices);
  const HeightMapBatch mb = HeightMapGenerator(b.points, b.tree, b.r_avg).compute(indices);
  size_t differing = 0;
  for (size_t k = 0; k < indices.size(); ++k) {
    double diff = 0;
    for (int c = 0; c < 48 * 48; ++c) diff = std::max(diff, double(std::abs(ma.maps[k * 2304 + c] - mb.maps[k * 2304 + c])));
    differing += diff > 1e-4;
    // The frames turn with the cloud.
    if (diff <= 1e-4) CHECK((R * ma.frames[k] - mb.frames[k]).norm() < 1e-6);
  }
  CHECK(differing == 0);
}

TEST_CASE("batches do not depend on the thread count", "[patch]") {
  const Cloud cloud(add_gaussian_noise(sample_mesh_by_area(test::make_cube(), {20000, 5}).points, 0.02, 6));
  const std::vector<Index> indices = some_indices(cloud.points.size(), 300);
  HeightMapParams one, two, three;
  one.threads = 1;
  two.threads = 2;
  three.threads = 3;
  const HeightMapBatch a = HeightMapGenerator(cloud.points, cloud.tree, cloud.r_avg, one).compute(indices);
  const HeightMapBatch b = HeightMapGenerator(cloud.points, cloud.tree, cloud.r_avg, two).compute(indices);
  const HeightMapBatch c = HeightMapGenerator(cloud.points, cloud.tree, cloud.r_avg, three).compute(indices);
  CHECK(a.maps == b.maps);
  CHECK(a.maps == c.maps);
  CHECK(a.frames == b.frames);
}

TEST_CASE("centres off the cloud work, isolated points give invalid zero maps", "[patch]") {
  Points points = sample_mesh_by_area(test::make_square(), {5000, 1}).points;
  points.emplace_back(50, 50, 50);  // an outlier far from everything
  const KdTree tree(points);
  const HeightMapGenerator maps(points, tree, 0.03);
  const HeightMapBatch batch = maps.compute({0, static_cast<Index>(points.size() - 1)});
  CHECK(batch.valid[0] == 1);
  CHECK(batch.valid[1] == 0);
  CHECK(batch.frames[1] == Mat3::Identity());
  for (int c = 0; c < 2304; ++c) REQUIRE(batch.maps[2304 + c] == 0.0f);
  const HeightMapBatch shifted = maps.compute_at({points[0] + Vec3(0.01, 0, 0)});
  CHECK(shifted.valid[0] == 1);
}

TEST_CASE("height-map input errors are clear", "[patch][errors]") {
  Points few = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const KdTree tree(few);
  REQUIRE_THROWS_WITH(HeightMapGenerator(few, tree, 0.5), Contains("3 points") && Contains("at least 4"));
  Points enough = sample_mesh_by_area(test::make_square(), {100, 1}).points;
  const KdTree tree2(enough);
  REQUIRE_THROWS_WITH(HeightMapGenerator(enough, tree2, 0.0), Contains("r_avg"));
  const HeightMapGenerator maps(enough, tree2, 0.1);
  REQUIRE_THROWS_WITH(maps.compute({100}), Contains("index 100") && Contains("100 points"));
}
