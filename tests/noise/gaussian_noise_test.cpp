#include "noise/gaussian_noise.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;

TEST_CASE("the noise sigma matches the requested level", "[noise]") {
  const Points clean(50000, Vec3(1, 2, 3));
  const double sigma = 0.0123;
  const Points noisy = add_gaussian_noise(clean, sigma, 5);
  Vec3 sum = Vec3::Zero(), sum2 = Vec3::Zero();
  for (size_t i = 0; i < clean.size(); ++i) {
    const Vec3 d = noisy[i] - clean[i];
    sum += d;
    sum2 += d.cwiseProduct(d);
  }
  const double n = static_cast<double>(clean.size());
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(sum[k] / n) < 4 * sigma / std::sqrt(n));
    CHECK(std::sqrt(sum2[k] / n) == Approx(sigma).epsilon(0.02));  // σ per coordinate
  }
  CHECK(add_gaussian_noise(clean, sigma, 5) == noisy);  // seeded
  REQUIRE_THROWS_AS(add_gaussian_noise(clean, -1, 5), Error);
}

TEST_CASE("random rotations are proper and seeded", "[noise]") {
  const Mat3 R = random_rotation(3);
  CHECK((R.transpose() * R - Mat3::Identity()).norm() < 1e-12);
  CHECK(R.determinant() == Approx(1.0));
  CHECK(random_rotation(3) == R);
  CHECK((random_rotation(4) - R).norm() > 1e-3);
}
