#include "geometry/pca_frame.h"

#include <Eigen/Eigenvalues>

namespace dfnf {

PcaFrame compute_pca_frame(const Points& points, const std::vector<Neighbor>& neighbors, const Vec3& p) {
  PcaFrame frame;
  if (neighbors.empty()) return frame;
  Mat3 covariance = Mat3::Zero();
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = points[nb.first] - p;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(neighbors.size());
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);  // ascending eigenvalues
  Vec3 mu1 = solver.eigenvectors().col(2);
  Vec3 mu3 = solver.eigenvectors().col(0);
  double first_moment = 0, third_moment = 0;
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = points[nb.first] - p;
    first_moment += d.dot(mu3);
    const double x = d.dot(mu1);
    third_moment += x * x * x;
  }
  if (first_moment < 0) mu3 = -mu3;
  if (third_moment < 0) mu1 = -mu1;
  frame.axes.col(0) = mu1;
  frame.axes.col(1) = mu3.cross(mu1);
  frame.axes.col(2) = mu3;
  frame.eigenvalues = {solver.eigenvalues()(2), solver.eigenvalues()(1), solver.eigenvalues()(0)};
  return frame;
}

}  // namespace dfnf
