#include "geometry/two_plane_fit.h"

#include <cmath>

#include "core/threads.h"

namespace dfnf {

namespace {

struct Plane {
  Vec3 normal, point;
};

// Weighted PCA plane of the neighbours with side[k] == which; false when support is too small.
bool refit(const Points& points, const std::vector<Neighbor>& neighbors, const std::vector<double>& weights,
           const std::vector<uint8_t>& side, uint8_t which, int min_support, Plane& plane) {
  Vec3 centroid = Vec3::Zero();
  double total = 0;
  int count = 0;
  const Vec3 origin = plane.point;  // relative coordinates keep precision at large offsets
  for (size_t k = 0; k < neighbors.size(); ++k)
    if (side[k] == which) {
      centroid += weights[k] * (points[neighbors[k].first] - origin);
      total += weights[k];
      ++count;
    }
  if (count < min_support || total <= 0) return false;
  centroid /= total;
  Mat3 covariance = Mat3::Zero();
  for (size_t k = 0; k < neighbors.size(); ++k)
    if (side[k] == which) {
      const Vec3 d = points[neighbors[k].first] - origin - centroid;
      covariance += weights[k] * d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  Vec3 normal = solver.eigenvectors().col(0);
  if (!normal.allFinite() || normal.norm() == 0) return false;
  normal.normalize();
  if (normal.dot(plane.normal) < 0) normal = -normal;
  plane.normal = normal;
  plane.point = origin + centroid;
  return true;
}

}  // namespace

TwoPlaneResult fit_two_planes(const Points& points, const Normals& normals, const std::vector<Neighbor>& neighbors,
                              const Vec3& p, const Vec3& n1, const Vec3& n2, double r_avg, const TwoPlaneParams& params) {
  TwoPlaneResult result;
  result.normal = result.n1 = n1;
  result.n2 = n2;
  if (n2.squaredNorm() == 0 || std::abs(n1.dot(n2)) > std::cos(params.min_angle_deg * M_PI / 180.0)) return result;
  const double h = params.weight_radius * r_avg;
  std::vector<double> weights(neighbors.size(), 1.0);
  if (h > 0)
    for (size_t k = 0; k < neighbors.size(); ++k) weights[k] = std::exp(-neighbors[k].second / (h * h));
  Plane a{n1.normalized(), p}, b{n2.normalized(), p};
  // First split by the neighbours' own normals, which does not favour either plane at p; then
  // by residuals.
  std::vector<uint8_t> side(neighbors.size());
  for (size_t k = 0; k < neighbors.size(); ++k) {
    const Vec3& nq = normals[neighbors[k].first];
    side[k] = std::abs(nq.dot(a.normal)) >= std::abs(nq.dot(b.normal)) ? 0 : 1;
  }
  for (int iteration = 0; iteration < params.iterations; ++iteration) {
    if (iteration > 0)
      for (size_t k = 0; k < neighbors.size(); ++k) {
        const Vec3& q = points[neighbors[k].first];
        side[k] = std::abs(a.normal.dot(q - a.point)) <= std::abs(b.normal.dot(q - b.point)) ? 0 : 1;
      }
    Plane next_a = a, next_b = b;
    if (!refit(points, neighbors, weights, side, 0, params.min_support, next_a) ||
        !refit(points, neighbors, weights, side, 1, params.min_support, next_b))
      break;  // one plane lost its support: keep the last pair
    a = next_a;
    b = next_b;
    if (std::abs(a.normal.dot(b.normal)) > std::cos(params.min_angle_deg * M_PI / 180.0)) return result;  // merged
  }
  // Distances to the two faces as half-planes bounded by the planes' intersection line: a
  // point beyond face A's end (on the side of plane B where A's neighbours are not) is nearest
  // to the edge, not to plane A's extension. Plane distances alone pick the wrong face outside
  // a convex edge.
  double side_a = 0, side_b = 0;  // where each face's neighbours lie relative to the other plane
  for (size_t k = 0; k < neighbors.size(); ++k) {
    const Vec3& q = points[neighbors[k].first];
    if (side[k] == 0) side_a += weights[k] * b.normal.dot(q - b.point);
    else side_b += weights[k] * a.normal.dot(q - a.point);
  }
  const double plane_a = a.normal.dot(p - a.point), plane_b = b.normal.dot(p - b.point);
  const Vec3 direction = a.normal.cross(b.normal);
  // A point of the line: the least-norm solution of n_a·x = n_a·c_a, n_b·x = n_b·c_b, (u·x = u·p).
  Mat3 system;
  system.row(0) = a.normal.transpose();
  system.row(1) = b.normal.transpose();
  system.row(2) = direction.normalized().transpose();
  const Vec3 rhs(a.normal.dot(a.point), b.normal.dot(b.point), direction.normalized().dot(p));
  const Vec3 on_line = system.colPivHouseholderQr().solve(rhs);
  const double to_line = (p - on_line).cross(direction.normalized()).norm();
  const double distance_a = plane_b * side_a >= 0 ? std::abs(plane_a) : to_line;
  const double distance_b = plane_a * side_b >= 0 ? std::abs(plane_b) : to_line;
  const bool nearer_a = distance_a != distance_b ? distance_a < distance_b : std::abs(plane_a) <= std::abs(plane_b);
  result.n1 = nearer_a ? a.normal : b.normal;
  result.n2 = nearer_a ? b.normal : a.normal;
  result.normal = result.n1;
  result.refined = true;
  return result;
}

}  // namespace dfnf
