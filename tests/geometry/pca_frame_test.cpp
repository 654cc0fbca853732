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

TEST_CASE("a centre far off its patch tips the point-centred frame, the centroid frame keeps the plane's normal",
          "[geometry]") {
  // A unit disc of the plane z = 0 seen from p = (0, 0, 0.6): about p the normal direction has
  // variance 0.36, more than the in-plane 0.25, so μ3 lies in the plane. About the centroid it is 0.
  Points pts;  // a symmetric grid, so that no mixed moment tilts the axes
  for (int x = -20; x <= 20; ++x)
    for (int y = -20; y <= 20; ++y)
      if (x * x + y * y <= 400) pts.emplace_back(x / 20.0, y / 20.0, 0);
  std::vector<Neighbor> all;
  for (size_t i = 0; i < pts.size(); ++i) all.emplace_back(i, 0.0);
  const Vec3 p(0, 0, 0.6);
  const PcaFrame about_point = compute_pca_frame(pts, all, p);
  const PcaFrame about_centroid = compute_pca_frame(pts, all, p, FrameCenter::Centroid);
  CHECK(std::abs(about_point.axes.col(2).z()) < 1e-9);
  CHECK(std::abs(about_point.axes.col(0).z()) > 1 - 1e-9);  // the normal is the largest axis there
  CHECK(about_centroid.axes.col(2).z() < -0.999);  // sign still by the moments about p: towards the points
  CHECK(about_centroid.axes.determinant() == Approx(1.0));
  CHECK(about_centroid.eigenvalues(2) == Approx(0.0).margin(1e-12));
}

TEST_CASE("frame centres parse by name and a wrong one names where it came from", "[geometry]") {
  CHECK(parse_frame_center("point", "x") == FrameCenter::Point);
  CHECK(parse_frame_center("centroid", "x") == FrameCenter::Centroid);
  CHECK(std::string(frame_center_name(FrameCenter::Centroid)) == "centroid");
  CHECK_THROWS_WITH(parse_frame_center("middle", "cfg.yaml: key 'height_map.frame_center'"),
                    Catch::Contains("height_map.frame_center") && Catch::Contains("middle"));
}
