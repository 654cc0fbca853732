#include "filter/position_update.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "noise/gaussian_noise.h"

#include <random>

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("the position update flattens a noisy plane with exact normals", "[filter]") {
  Points points = sample_mesh_by_area(test::make_square(), {5000, 1}).points;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> gauss(0, 0.01);
  for (Vec3& p : points) p.z() = gauss(rng);
  const Points before = points;
  const Normals normals(points.size(), Vec3::UnitZ());
  update_positions(points, normals);
  double z2 = 0, tangential = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    z2 += points[i].z() * points[i].z();
    tangential = std::max(tangential, (points[i] - before[i]).head<2>().norm());
  }
  CHECK(std::sqrt(z2 / points.size()) < 0.25 * 0.01);
  CHECK(tangential < 1e-12);  // with n = z, points only move along z
}

TEST_CASE("the noise along the normals is measured: σ on a noisy plane, 0 on an exact one", "[filter]") {
  Points points = sample_mesh_by_area(test::make_square(), {5000, 1}).points;
  const Normals normals(points.size(), Vec3::UnitZ());
  const NormalNoise exact = estimate_normal_noise(points, normals);
  CHECK(exact.sigma < 1e-12);
  CHECK(exact.spacing > 0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0, 0.004);
  for (Vec3& p : points) p.z() = gauss(rng);
  const NormalNoise noisy = estimate_normal_noise(points, normals);
  CHECK(noisy.sigma == Approx(0.004).epsilon(0.1));
  CHECK(noisy.spacing == Approx(exact.spacing).epsilon(0.1));
  REQUIRE_THROWS_WITH(estimate_normal_noise(points, Normals(3, Vec3::UnitZ())), Contains("3 normals"));
  REQUIRE_THROWS_WITH(estimate_normal_noise(Points(5, Vec3::Zero()), Normals(5, Vec3::UnitZ())), Contains("5 points"));
}

TEST_CASE("on a cube with exact normals the edges stay sharp", "[filter]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_cube(), {20000, 3});
  Points points = s.points;
  update_positions(points, s.normals);
  double worst_off_face = 0, sum2 = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    // Each point stays on the plane of its own face: its coordinate along the face normal is 1.
    const double off = std::abs(points[i].dot(s.normals[i]) - 1.0);
    worst_off_face = std::max(worst_off_face, off);
    sum2 += off * off;
  }
  const double diagonal = 2 * std::sqrt(3.0);
  CHECK(std::sqrt(sum2 / points.size()) / diagonal < 0.3e-3);  // the floor of a converging update
  CHECK(worst_off_face < 0.01);
  // The plain (unweighted) update pulls points across the crease.
  Points plain = s.points;
  PositionUpdateParams params;
  params.normal_sigma = 0;
  update_positions(plain, s.normals, params);
  double plain2 = 0;
  for (size_t i = 0; i < plain.size(); ++i) plain2 += std::pow(plain[i].dot(s.normals[i]) - 1.0, 2);
  CHECK(plain2 > 4 * sum2);
}

TEST_CASE("the position update keeps order and checks its input", "[filter][errors]") {
  Points points = sample_mesh_by_area(test::make_square(), {100, 1}).points;
  REQUIRE_THROWS_WITH(update_positions(points, Normals(99, Vec3::UnitZ())), Contains("99 normals"));
  Points few(10, Vec3::Zero());
  REQUIRE_THROWS_WITH(update_positions(few, Normals(10, Vec3::UnitZ())), Contains("10 points"));
}

TEST_CASE("with exact normals the two walls of a thin slab stay apart", "[filter]") {
  // Two 2×2 sheets 0.04 apart (about 1.4 sample spacings): every point's 20 nearest
  // neighbours reach the far wall, whose normals are parallel and pass the normal weight.
  const double gap = 0.04;
  Points points = sample_mesh_by_area(test::make_square(), {5000, 1}).points;
  const size_t half = points.size();
  for (size_t i = 0; i < half; ++i) points.push_back(points[i] + Vec3(0.013, 0.007, gap));
  const Normals normals(points.size(), Vec3::UnitZ());
  auto rms_off_wall = [&](const Points& moved) {
    double sum2 = 0;
    for (size_t i = 0; i < moved.size(); ++i) sum2 += std::pow(moved[i].z() - (i < half ? 0.0 : gap), 2);
    return std::sqrt(sum2 / moved.size());
  };
  Points weighted = points;
  update_positions(weighted, normals);
  CHECK(rms_off_wall(weighted) < 0.05 * gap);
  PositionUpdateParams params;
  params.sheet_scale = 0;  // without the sheet weight the walls pull each other in
  Points plain = points;
  update_positions(plain, normals, params);
  CHECK(rms_off_wall(plain) > 0.2 * gap);
}

TEST_CASE("the position update gives the same bytes for every thread count", "[filter]") {
  // A noise-free sphere: the sheet weight's σ_d comes from the mean spacing, a sum over all
  // points, whose rounding must not depend on how the points are split among threads.
  const SurfaceSamples s = sample_mesh_by_area(test::make_icosphere(3), {4000, 5});
  Normals normals = s.normals;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> tilt(0, 0.05);
  for (Vec3& n : normals) n = (n + Vec3(tilt(rng), tilt(rng), tilt(rng))).normalized();
  std::vector<Points> results;
  for (int threads : {1, 2, 3, 7}) {
    Points points = s.points;
    PositionUpdateParams params;
    params.threads = threads;
    update_positions(points, normals, params);
    results.push_back(points);
  }
  for (size_t t = 1; t < results.size(); ++t)
    for (size_t i = 0; i < results[0].size(); ++i) REQUIRE(results[t][i] == results[0][i]);
}

TEST_CASE("an exact plane with exact normals stays exactly on its plane", "[filter]") {
  Points points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) points.emplace_back(0.025 * i, 0.025 * j, 0.0);
  update_positions(points, Normals(points.size(), Vec3::UnitZ()));
  for (const Vec3& p : points) REQUIRE(p.z() == 0.0);
}
