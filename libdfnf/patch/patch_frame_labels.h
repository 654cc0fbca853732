#pragma once
/// \file
/// Moving normals between the world frame and a patch's eigen-space (paper §6;
/// docs/method.md, "Height maps"): n_local = Eᵀ n, and back n = E n_local.
#include "core/types.h"

namespace dfnf {

/// Eᵀ n, flipped so that z ≥ 0. Normals are unoriented; the flip makes the regression target
/// unique. (A label with z = 0 exactly keeps its sign.)
Vec3 normal_to_patch_label(const Mat3& frame, const Vec3& normal);

/// The 6-vector label of a feature point: each half mapped and flipped on its own.
Eigen::Matrix<double, 6, 1> normals_to_patch_label(const Mat3& frame, const Vec3& dominant, const Vec3& secondary);

/// E n_local, normalized. A zero output stays zero.
Vec3 patch_output_to_normal(const Mat3& frame, const Vec3& local);

}  // namespace dfnf
