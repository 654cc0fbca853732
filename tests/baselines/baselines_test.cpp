#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "baselines/normal_baselines.h"
#include "baselines/position_baselines.h"
#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "noise/gaussian_noise.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

// Distance from p to the surface of the cube [-1, 1]³.
double distance_to_cube(const Vec3& p) {
  const Vec3 q = p.cwiseAbs();
  if ((q.array() <= 1.0).all()) return 1.0 - q.maxCoeff();  // inside: to the nearest face
  return (q.array() - 1.0).cwiseMax(0.0).matrix().norm();
}

double rms_distance(const Points& points) {
  double sum = 0;
  for (const Vec3& p : points) sum += std::pow(distance_to_cube(p), 2);
  return std::sqrt(sum / points.size());
}

// The regime the defaults are set for: 20K samples, σ = 1 % of the diagonal (≈ one spacing).
struct NoisyCube {
  SurfaceSamples clean = sample_mesh_by_area(test::make_cube(), {20000, 5});
  Points noisy = add_gaussian_noise(clean.points, 0.01 * 2 * std::sqrt(3.0), 6);
};

}  // namespace

TEST_CASE("every normal baseline returns one unit normal per point, right on flat faces", "[baselines]") {
  const NoisyCube cube;
  for (const std::string& method : normal_baseline_names()) {
    INFO(method);
    const Normals normals = estimate_baseline_normals(method, cube.noisy);
    REQUIRE(normals.size() == cube.noisy.size());
    double flat2 = 0;
    size_t flat = 0;
    for (size_t i = 0; i < normals.size(); ++i) {
      REQUIRE(std::abs(normals[i].norm() - 1.0) < 1e-9);
      // Far from every edge (all other coordinates well inside), the face normal is exact.
      const Vec3 q = cube.clean.points[i].cwiseAbs();
      int axis;
      q.maxCoeff(&axis);
      bool interior = true;
      for (int d = 0; d < 3; ++d)
        if (d != axis && q[d] > 0.6) interior = false;
      if (interior) {
        flat2 += std::pow(std::acos(std::min(1.0, std::abs(normals[i].dot(cube.clean.normals[i])))), 2);
        ++flat;
      }
    }
    REQUIRE(flat > 1000);
    CHECK(std::sqrt(flat2 / flat) * 180 / M_PI < 6.0);
  }
}

TEST_CASE("every position baseline moves a noisy cube towards its surface", "[baselines]") {
  const NoisyCube cube;
  const double before = rms_distance(cube.noisy);
  PositionBaselineParams params;
  params.wlop.iterations = 10;
  for (const std::string& method : position_baseline_names()) {
    INFO(method);
    const FilteredCloud out = run_position_baseline(method, cube.noisy, params);
    CHECK(out.points.size() == cube.noisy.size());  // WLOP keeps 100 % but not the order
    CHECK(out.keeps_order == (method != "wlop"));
    for (const Vec3& n : out.normals) REQUIRE(std::abs(n.norm() - 1.0) < 1e-9);
    CHECK(rms_distance(out.points) < 0.8 * before);
  }
}

TEST_CASE("pca+lu2018 is pca+update with the plain update, and each filter has its own rounds", "[baselines]") {
  const NoisyCube cube;
  PositionBaselineParams params;
  params.lu2018.rounds = 2;
  params.lu2018.update.iterations = 3;
  params.pca_update.rounds = 2;
  params.pca_update.update.iterations = 3;
  params.pca_update.update.normal_sigma = 0;
  params.pca_update.update.sheet_scale = 0;
  int rounds = 0;
  const FilteredCloud plain =
      run_position_baseline("pca+lu2018", cube.noisy, params, [&](int, const Points&, const Normals&) { ++rounds; });
  CHECK(rounds == 2);
  const FilteredCloud same = run_position_baseline("pca+update", cube.noisy, params);
  REQUIRE(plain.points.size() == same.points.size());
  double largest = 0;
  for (size_t i = 0; i < plain.points.size(); ++i) largest = std::max(largest, (plain.points[i] - same.points[i]).norm());
  CHECK(largest < 1e-12);
  rounds = 0;
  run_position_baseline("jet-smooth", cube.noisy, params, [&](int, const Points&, const Normals&) { ++rounds; });
  CHECK(rounds == 0);  // not update-driven
  CHECK(is_update_filter("pca+lu2018"));
  CHECK_FALSE(is_update_filter("wlop"));
  params.lu2018.rounds = 0;
  REQUIRE_THROWS_WITH(run_position_baseline("pca+lu2018", cube.noisy, params), Contains("at least 1"));
}

TEST_CASE("the baselines reject unknown names and too few points", "[baselines][errors]") {
  const NoisyCube cube;
  REQUIRE_THROWS_WITH(estimate_baseline_normals("hough", cube.noisy), Contains("unknown normal estimator 'hough'"));
  REQUIRE_THROWS_WITH(run_position_baseline("rimls", cube.noisy), Contains("unknown position filter 'rimls'"));
  const Points few(cube.noisy.begin(), cube.noisy.begin() + 50);
  REQUIRE_THROWS_WITH(estimate_baseline_normals("pca", few), Contains("50 points are too few"));
  REQUIRE_THROWS_WITH(estimate_baseline_normals("jet", few), Contains("50 points are too few"));
  REQUIRE_THROWS_WITH(run_position_baseline("jet-smooth", few), Contains("50 points are too few"));
  const Points same(100, Vec3(1, 2, 3));
  REQUIRE_THROWS_WITH(estimate_baseline_normals("vcm", same), Contains("coincide"));
}
