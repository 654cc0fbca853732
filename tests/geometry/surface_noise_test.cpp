#include "geometry/surface_noise.h"

#include <catch2/catch.hpp>

#include <random>

#include "core/error.h"
#include "filter/position_update.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "io/read_mesh.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

// `count` uniform samples of the unit sphere, moved radially by N(0, σ²); their exact normals.
Points sphere_samples(size_t count, double sigma, Normals* normals = nullptr) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0, 1);
  Points points(count);
  if (normals) normals->resize(count);
  for (size_t i = 0; i < count; ++i) {
    const Vec3 direction = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    points[i] = direction * (1 + sigma * gauss(rng));
    if (normals) (*normals)[i] = direction;
  }
  return points;
}

}  // namespace

TEST_CASE("the surface noise is σ on a noisy plane and on a noisy sphere", "[geometry]") {
  Points plane = sample_mesh_by_area(test::make_square(), {5000, 1}).points;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss(0, 0.004);
  for (Vec3& p : plane) p.z() = gauss(rng);
  CHECK(estimate_surface_noise(plane) == Approx(0.004).epsilon(0.1));
  CHECK(estimate_surface_noise(sphere_samples(5000, 0.004)) == Approx(0.004).epsilon(0.1));
}

TEST_CASE("the surface noise is σ where the noise reaches twice the spacing, which the k nearest miss", "[geometry]") {
  const double sigma = 0.05;  // the sphere's 20,000 samples are r_avg ≈ 0.0245 apart
  const Points sphere = sphere_samples(20000, sigma);
  CHECK(estimate_surface_noise(sphere) == Approx(sigma).epsilon(0.08));  // 0.942 σ
  SurfaceNoiseParams nearest_only;
  nearest_only.refinements = 0;
  CHECK(estimate_surface_noise(sphere, nearest_only) < 0.7 * sigma);  // 0.57 σ
}

TEST_CASE("curvature is not read as noise, where the offsets along the normals read it", "[geometry]") {
  Normals normals;
  const Points sphere = sphere_samples(5000, 0.0, &normals);
  const double along_normals = estimate_normal_noise(sphere, normals).sigma;  // the sag of a neighbourhood
  REQUIRE(along_normals > 1e-3);
  CHECK(estimate_surface_noise(sphere) < 0.02 * along_normals);
  // A cylinder's height function is quadratic in the frame too; its creases at the caps are a
  // minority that the median ignores.
  const Points cylinder = sample_mesh_by_area(test::make_cylinder(256), {8000, 2}).points;
  CHECK(estimate_surface_noise(cylinder) < 1e-4);
}

TEST_CASE("the surface noise is the same with any thread count", "[geometry]") {
  const Points sphere = sphere_samples(3000, 0.01);
  SurfaceNoiseParams one, two;
  one.threads = 1;
  two.threads = 2;
  CHECK(estimate_surface_noise(sphere, one) == estimate_surface_noise(sphere, two));
}

TEST_CASE("the surface noise rejects too few neighbours or points, and skips degenerate ones", "[geometry]") {
  SurfaceNoiseParams small;
  small.k = 6;
  REQUIRE_THROWS_WITH(estimate_surface_noise(sphere_samples(100, 0), small), Contains("k = 6"));
  REQUIRE_THROWS_WITH(estimate_surface_noise(sphere_samples(20, 0)), Contains("20 points"));
  SurfaceNoiseParams no_height;
  no_height.height_span = 0;
  REQUIRE_THROWS_WITH(estimate_surface_noise(sphere_samples(100, 0), no_height), Contains("height_span"));
  Points line(50);
  for (size_t i = 0; i < line.size(); ++i) line[i] = Vec3(0.1 * i, 0, 0);
  CHECK(estimate_surface_noise(line) == 0);
}

TEST_CASE("the fine scale keeps a shape's own detail out of the noise, and noise in it", "[geometry]") {
  // cheese's small holes and ridges are not quadrics across 21 samples; across 9 they nearly are.
  const Points clean = sample_mesh_by_area(read_mesh(test::real_mesh_path("cheese")), {20000, 5}).points;
  SurfaceNoiseParams coarse_only;
  coarse_only.fine_k = 0;
  const double coarse = estimate_surface_noise(clean, coarse_only);
  const double noise = estimate_surface_noise(clean);
  REQUIRE(coarse > 0);
  CHECK(noise < 0.4 * coarse);
  // Gaussian noise reads about the same at both scales, so the coarse estimate stands.
  const Points noisy = sphere_samples(5000, 0.004);
  const double plain = estimate_surface_noise(noisy, coarse_only);
  CHECK(estimate_surface_noise(noisy) >= 0.9 * plain);
  const SurfaceNoiseParams scales;
  const double expected = scales.fine_ratio - scales.fine_slope * 0.5;  // σ̂_k = 0.5 r_avg
  CHECK(combine_noise_scales(0.01, 0.0101 * expected, 0.02, scales) == Approx(0.01));
  CHECK(combine_noise_scales(0.01, 0.005 * expected, 0.02, scales) == Approx(0.005));
  CHECK(combine_noise_scales(0.01, 0.005 * expected, 0, scales) == 0.01);
  CHECK(combine_noise_scales(0.01, 0.0045, 0.02, coarse_only) == 0.01);
  SurfaceNoiseParams bad;
  bad.fine_k = 5;
  REQUIRE_THROWS_WITH(estimate_surface_noise(noisy, bad), Contains("fine_k = 5"));
}
