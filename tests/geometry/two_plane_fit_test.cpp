#include "geometry/two_plane_fit.h"

#include <catch2/catch.hpp>

#include <random>

using namespace dfnf;

namespace {

double angle_deg(const Vec3& a, const Vec3& b) { return std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180 / M_PI; }

// A convex 90° edge along y: face A = {z = 0, x ≤ 0} (normal z), face B = {x = 0, z ≤ 0}
// (normal x), sampled on a grid with spacing 1, each point with its exact face normal.
struct Edge {
  Points points;
  Normals normals;
  Edge() {
    for (int i = -8; i <= 8; ++i)
      for (int j = 0; j <= 8; ++j) {
        points.emplace_back(-j, i, 0);
        normals.push_back(Vec3::UnitZ());
        if (j > 0) {
          points.emplace_back(0, i, -j);
          normals.push_back(Vec3::UnitX());
        }
      }
  }
  std::vector<Neighbor> all() const {
    std::vector<Neighbor> out;
    for (size_t k = 0; k < points.size(); ++k) out.emplace_back(k, points[k].squaredNorm());
    return out;
  }
};

}  // namespace

TEST_CASE("two-plane fit recovers both faces of an edge from rough normals", "[geometry]") {
  const Edge edge;
  const Vec3 rough1 = Eigen::AngleAxisd(0.15, Vec3::UnitY()) * Vec3::UnitZ();
  const Vec3 rough2 = Eigen::AngleAxisd(-0.15, Vec3::UnitY()) * Vec3::UnitX();
  TwoPlaneParams params;
  params.weight_radius = 0;
  const TwoPlaneResult fit = fit_two_planes(edge.points, edge.normals, edge.all(), Vec3(-2, 0, 0.1), rough1, rough2, 1.0, params);
  REQUIRE(fit.refined);
  CHECK(angle_deg(fit.normal, Vec3::UnitZ()) < 1.0);  // p lies on face A
  CHECK(angle_deg(fit.n2, Vec3::UnitX()) < 1.0);
}

TEST_CASE("the point takes the nearer face as a half-plane, not the nearer plane", "[geometry]") {
  const Edge edge;
  TwoPlaneParams params;
  params.weight_radius = 0;
  // Above face A, 0.3 from plane B's extension but 0.8 from face A: face A is nearer, since
  // face B ends at the edge (its distance is √(0.3² + 0.8²)).
  const TwoPlaneResult outside =
      fit_two_planes(edge.points, edge.normals, edge.all(), Vec3(-0.3, 0, 0.8), Vec3::UnitZ(), Vec3::UnitX(), 1.0, params);
  CHECK(angle_deg(outside.normal, Vec3::UnitZ()) < 1.0);
  // Below face B's start on the other side: face B is nearer.
  const TwoPlaneResult on_b =
      fit_two_planes(edge.points, edge.normals, edge.all(), Vec3(0.2, 0, -3), Vec3::UnitZ(), Vec3::UnitX(), 1.0, params);
  CHECK(angle_deg(on_b.normal, Vec3::UnitX()) < 1.0);
}

TEST_CASE("a near-parallel pair is one plane and stays unrefined", "[geometry]") {
  const Edge edge;
  const Vec3 n2 = Eigen::AngleAxisd(0.05, Vec3::UnitY()) * Vec3::UnitZ();
  const TwoPlaneResult fit = fit_two_planes(edge.points, edge.normals, edge.all(), Vec3(-2, 0, 0), Vec3::UnitZ(), n2, 1.0);
  CHECK_FALSE(fit.refined);
  CHECK(fit.normal == Vec3::UnitZ());
  const TwoPlaneResult no_pair =
      fit_two_planes(edge.points, edge.normals, edge.all(), Vec3(-2, 0, 0), Vec3::UnitZ(), Vec3::Zero(), 1.0);
  CHECK_FALSE(no_pair.refined);
}
