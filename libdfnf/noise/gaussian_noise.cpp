#include "noise/gaussian_noise.h"

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/error.h"

namespace dfnf {

Points add_gaussian_noise(const Points& points, double sigma, uint64_t seed) {
  if (!(sigma >= 0) || !std::isfinite(sigma)) throw Error("noise: sigma must be a finite non-negative number");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Points noisy(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double x = gauss(rng), y = gauss(rng), z = gauss(rng);
    noisy[i] = points[i] + sigma * Vec3(x, y, z);
  }
  return noisy;
}

Points add_range_noise(const Points& points, const Normals& directions, double sigma, uint64_t seed) {
  if (!(sigma >= 0) || !std::isfinite(sigma)) throw Error("noise: sigma must be a finite non-negative number");
  if (directions.size() != points.size()) throw Error("range noise: one direction per point is needed");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Points noisy(points.size());
  for (size_t i = 0; i < points.size(); ++i) noisy[i] = points[i] + sigma * gauss(rng) * directions[i];
  return noisy;
}

Mat3 random_rotation(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::Quaterniond q;
  do {
    const double w = gauss(rng), x = gauss(rng), y = gauss(rng), z = gauss(rng);
    q = Eigen::Quaterniond(w, x, y, z);
  } while (q.norm() < 1e-9);
  return q.normalized().toRotationMatrix();
}

Points rotate(const Points& points, const Mat3& rotation) {
  Points out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = rotation * points[i];
  return out;
}

}  // namespace dfnf
