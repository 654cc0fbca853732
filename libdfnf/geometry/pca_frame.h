#pragma once
/// \file
/// The PCA frame of a patch about its centre point (paper Eq. 1), made unique.
#include <vector>

#include "core/types.h"
#include "geometry/kd_tree.h"

namespace dfnf {

/// E = [μ1 μ2 μ3] as columns, λ1 ≥ λ2 ≥ λ3, from C_p = (1/|χ|) Σ (p − p_i)(p − p_i)ᵀ.
///
/// Sign convention, chosen so that the frame depends only on the patch's geometry and therefore
/// turns with the cloud under any rotation:
///   - μ3 points to the side where the neighbours lie on average: Σ (p_i − p)·μ3 ≥ 0;
///   - μ1 points to the side of positive third moment: Σ ((p_i − p)·μ1)³ ≥ 0;
///   - μ2 = μ3 × μ1, so that μ1 × μ2 = μ3 (a right-handed frame, det E = +1).
/// Computed in double about p, so large coordinate offsets cost no precision.
struct PcaFrame {
  Mat3 axes = Mat3::Identity();  ///< columns μ1, μ2, μ3
  Vec3 eigenvalues = Vec3::Zero();  ///< λ1, λ2, λ3
};

/// `neighbors` index into `points`; the centre `p` need not be one of the points.
PcaFrame compute_pca_frame(const Points& points, const std::vector<Neighbor>& neighbors, const Vec3& p);

}  // namespace dfnf
