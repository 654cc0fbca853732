#pragma once
/// \file
/// The noise of a point cloud about its own surface, measured so that curvature does not count
/// as noise: each point's k nearest neighbours (itself included) are fitted, in their PCA frame,
/// with a quadric height function z = a x² + b xy + c y² + d x + e y + f (a 2-jet, as CGAL's
/// jet fitting does), and the fit's residual is the point's noise sample:
///
///   s_i = √(Σ r_j² / (m − 6)),  m = k + 1 points, 6 parameters,
///
/// which is unbiased for the variance of Gaussian noise along the normal on any surface that a
/// quadric describes across the neighbourhood. σ̂ is the median of s_i over the points, so the
/// minority whose neighbourhood spans a crease (where no quadric fits) does not raise it.
///   - exact samples of a plane, a sphere or a cylinder: σ̂ ≈ 0 (up to the cubic term);
///   - Gaussian noise of σ along the normal of a smooth surface: σ̂ → σ (slightly less where σ
///     approaches the spacing, since the frame then tilts into the noise).
/// The normals are not needed, so a net's error does not enter either.
#include "core/types.h"

namespace dfnf {

struct SurfaceNoiseParams {
  int k = 20;       ///< neighbours per fit (at least 7: six parameters and one residual)
  int threads = 0;  ///< 0 = all cores; the result does not depend on it
};

/// σ̂ of `points` (N×3) as above, in the points' units. A point whose neighbourhood is
/// degenerate for the fit (collinear, or repeated points) gives no sample; 0 if none does.
/// Throws dfnf::Error if N ≤ k or k < 7.
double estimate_surface_noise(const Points& points, const SurfaceNoiseParams& params = {});

}  // namespace dfnf
