#include "patch/patch_frame_labels.h"

namespace dfnf {

Vec3 normal_to_patch_label(const Mat3& frame, const Vec3& normal) {
  Vec3 local = frame.transpose() * normal;
  if (local.z() < 0) local = -local;
  return local;
}

Eigen::Matrix<double, 6, 1> normals_to_patch_label(const Mat3& frame, const Vec3& dominant, const Vec3& secondary) {
  Eigen::Matrix<double, 6, 1> label;
  label << normal_to_patch_label(frame, dominant), normal_to_patch_label(frame, secondary);
  return label;
}

Vec3 patch_output_to_normal(const Mat3& frame, const Vec3& local) {
  const Vec3 n = frame * local;
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace dfnf
