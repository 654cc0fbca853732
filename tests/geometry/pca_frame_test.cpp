#include "geometry/pca_frame.h"

#include <catch2/catch.hpp>
#include <random>

#include "noise/gaussian_noise.h"

using namespace dfnf;

TEST_CASE("the PCA frame of a tilted plane patch has μ3 along the plane normal", "[geometry]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Points pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(2 * u(rng), u(rng), 0.05 + 0.001 * u(rng));  // p lies below
  const Mat3 R = random_rotation(11);
  const Points rotated = rotate(pts, R);
  std::vector<Neighbor> all;
  for (size_t i = 0; i < pts.size(); ++i) all.emplace_back(i, 0.0);
  const PcaFrame frame = compute_pca_frame(rotated, all, Vec3::Zero());
  CHECK((frame.axes.col(2) - R * Vec3::UnitZ()).norm() < 1e-2);  // sign: towards the points
  CHECK(std::abs(frame.axes.col(0).dot(R * Vec3::UnitX())) > 0.99);  // the long axis first
  CHECK(frame.axes.determinant() == Approx(1.0));
  CHECK((frame.axes.transpose() * frame.axes - Mat3::Identity()).norm() < 1e-12);
  CHECK(frame.eigenvalues(0) >= frame.eigenvalues(1));
  CHECK(frame.eigenvalues(1) >= frame.eigenvalues(2));
}
