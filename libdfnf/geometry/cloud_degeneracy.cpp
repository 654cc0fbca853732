#include "geometry/cloud_degeneracy.h"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <cmath>

namespace dfnf {

namespace {

struct Spread {
  double extent = 0;
  Vec3 lambda = Vec3::Zero();  // ascending eigenvalues of the covariance, scaled by the extent
  Vec3 thinnest = Vec3::UnitZ();
};

Spread measure_spread(const Points& points) {
  Spread s;
  if (points.empty()) return s;
  Vec3 mean = Vec3::Zero();
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    mean += p;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  mean /= static_cast<double>(points.size());
  s.extent = (hi - lo).norm();
  if (!(s.extent > 0)) return s;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Vec3 d = (p - mean) / s.extent;  // scaled, so that the tolerance is relative
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(points.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  s.lambda = solver.eigenvalues();  // ascending
  s.thinnest = solver.eigenvectors().col(0).normalized();
  return s;
}

}  // namespace

Degeneracy detect_degeneracy(const Points& points, double relative_tolerance) {
  if (points.size() < 2) return Degeneracy::Coincident;
  const Spread spread = measure_spread(points);
  if (!(spread.extent > 0)) return Degeneracy::Coincident;
  const Vec3& lambda = spread.lambda;
  const double tol2 = relative_tolerance * relative_tolerance;
  if (lambda[1] <= tol2 * lambda[2]) return Degeneracy::Collinear;
  if (lambda[0] <= tol2 * lambda[2]) return Degeneracy::Coplanar;
  return Degeneracy::None;
}

Vec3 plane_normal(const Points& points) { return measure_spread(points).thinnest; }

std::string degeneracy_warning(Degeneracy degeneracy, const std::string& path, size_t points) {
  switch (degeneracy) {
    case Degeneracy::None: return "";
    case Degeneracy::Coplanar:
      return fmt::format("{}: all {} points lie on one plane: every normal is set to that plane's, no point moves, "
                         "and there are no features",
                         path, points);
    case Degeneracy::Collinear:
      return fmt::format("{}: all {} points lie on one line: a normal is undefined there (any direction perpendicular "
                         "to the line), so the output normals are arbitrary",
                         path, points);
    case Degeneracy::Coincident: return fmt::format("{}: all {} points coincide", path, points);
  }
  return "";
}

}  // namespace dfnf
