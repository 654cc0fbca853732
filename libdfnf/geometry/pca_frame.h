#pragma once
/// \file
/// The PCA frame of a patch about its centre point (paper Eq. 1), made unique; or, as an
/// option, about the centroid of the patch.
#include <string>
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

/// Where the covariance is taken. About p is the paper's Eq. 1. About the patch's centroid, a
/// noisy p's own offset from the surface, δ, does not add δ² to the normal's variance: at
/// σ ≈ r_avg and r = 5 r_avg that term brings λ3 close to λ2, and μ3 then often lies in the
/// surface (docs/training.md, "The shipped models", measures both frames).
enum class FrameCenter { Point, Centroid };

/// `neighbors` index into `points`; the centre `p` need not be one of the points. The sign
/// rules above use moments about p whichever `center` the covariance uses.
PcaFrame compute_pca_frame(const Points& points, const std::vector<Neighbor>& neighbors, const Vec3& p,
                           FrameCenter center = FrameCenter::Point);

/// "point" or "centroid"; anything else throws dfnf::Error naming `where`.
FrameCenter parse_frame_center(const std::string& name, const std::string& where);
const char* frame_center_name(FrameCenter center);

}  // namespace dfnf
