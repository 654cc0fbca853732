#include "geometry/pca_frame.h"

#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace dfnf {

PcaFrame compute_pca_frame(const Points& points, const std::vector<Neighbor>& neighbors, const Vec3& p,
                           FrameCenter center) {
  PcaFrame frame;
  if (neighbors.empty()) return frame;
  Vec3 origin = p;
  if (center == FrameCenter::Centroid) {
    Vec3 offset = Vec3::Zero();  // summed about p, so that large coordinates cost no precision
    for (const Neighbor& nb : neighbors) offset += points[nb.first] - p;
    origin = p + offset / static_cast<double>(neighbors.size());
  }
  Mat3 covariance = Mat3::Zero();
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = points[nb.first] - origin;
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

FrameCenter parse_frame_center(const std::string& name, const std::string& where) {
  if (name == "point") return FrameCenter::Point;
  if (name == "centroid") return FrameCenter::Centroid;
  throw Error(where + ": '" + name + "' is not a frame centre; use point or centroid");
}

const char* frame_center_name(FrameCenter center) { return center == FrameCenter::Centroid ? "centroid" : "point"; }

}  // namespace dfnf
