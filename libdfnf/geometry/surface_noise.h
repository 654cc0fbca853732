#pragma once
/// \file
/// The noise of a point cloud about its own surface, measured so that neither curvature nor the
/// neighbourhood's shape biases it. Each sampled point p gets one noise sample s_p, the residual
/// scale of a quadric height fit z = a x² + b xy + c y² + d x + e y + f (a 2-jet, as CGAL's jet
/// fitting does) to m = k + 1 points around it:
///
///   s_p = √(Σ r_j² / (m − 6)),
///
/// unbiased for the variance of Gaussian noise along the normal on any surface that a quadric
/// describes across the neighbourhood. σ̂ is the median of s_p (so the minority of fits that span
/// a crease does not raise it), corrected for the median of a χ² (Wilson–Hilferty).
///
/// Which m points: a ball of p's k nearest neighbours leaves out the neighbours that the noise
/// carried furthest along the normal, so where σ nears the spacing it reads low (0.57 σ at
/// σ = 2 r_avg on a sphere). So the estimate is refined `refinements` times: each pass takes the
/// ball about p of radius √(ρ² + (height_span·σ̂)²), ρ being p's k-th neighbour distance and σ̂
/// the previous pass's estimate, fits its PCA frame, and keeps the m points nearest to p *in
/// that frame's tangent plane*: a cylinder, which cuts no height within height_span·σ̂.
///   - exact samples of a plane, a sphere or a cylinder: σ̂ ≈ 0 (up to the cubic term);
///   - Gaussian noise of σ = 2 r_avg on a sphere: σ̂ = 0.94 σ (0.57 σ with no refinement);
///   - the seed-7 training clouds at 0.5–2 % noise (docs/tuning/noise_estimate.md): 0.87–1.11 σ
///     on every mesh but cheese, whose clean samples alone read as much as its noise (anchor at
///     2 %: 1.07 σ, against 0.49 σ with no refinement);
///   - the same meshes with 5,000 points at 0.5 %: 1.03–1.29 σ, cheese 3.0 σ (a sparse cloud's
///     estimate is high, so filtering moves it further than its noise).
/// Detail of the shape finer than the fit's reach (small holes, ridges, window recesses) is
/// not a quadric across m points either, and reads as noise. Across fine_k + 1 = 9 points it
/// nearly is, while noise reads about the same there. So σ̂ is measured at both scales, and
/// where the fine one falls short of what noisy clouds give, σ̂ is lowered in proportion
/// (SurfaceNoiseParams::fine_ratio): cheese's clean samples read 0.30 r_avg at 21 points and
/// 0.06 at 9, the clean building scan 0.25 and 0.16, a noisy icosahedron 0.35 and 0.32.
/// The normals are not needed, so a net's error does not enter either.
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace dfnf {

class KdTree;

struct SurfaceNoiseParams {
  int k = 20;              ///< neighbours per fit (at least 7: six parameters and one residual)
  int refinements = 2;     ///< cylinder passes after the k-nearest pass (0 = the k-nearest fit alone)
  double height_span = 3;  ///< the cylinder's half-height, × the previous σ̂
  size_t max_samples = 20000;  ///< points sampled (every ⌈N / this⌉-th); all of a smaller cloud
  int threads = 0;         ///< 0 = all cores; the result does not depend on it
  /// The fine scale: σ̂ is measured again with fine_k neighbours per fit. Noise reads nearly
  /// the same at both scales, detail of the shape finer than the k-neighbourhood far less at
  /// the fine one. 0 = the k scale alone; else at least 7.
  int fine_k = 8;
  /// Where the noise is the shape's own: σ̂_fine / σ̂_k, with x = σ̂_k / r_avg, is expected to be
  /// at least fine_ratio − fine_slope·x (a line under nine in ten of the noisy training clouds
  /// at 0.5–2 % noise, docs/tuning/noise_estimate.md). The noise is σ̂_k scaled down by how
  /// far the ratio falls under that line: min(σ̂_k, σ̂_fine / (fine_ratio − fine_slope·x)),
  /// the divisor held at 0.5 or more.
  double fine_ratio = 0.913;
  double fine_slope = 0.124;
};

/// The noise of the two scales: `coarse` (σ̂ with k neighbours), lowered by `fine` (σ̂ with
/// fine_k) as above, `r_avg` being the cloud's spacing; `coarse` if fine_k or r_avg is 0.
double combine_noise_scales(double coarse, double fine, double r_avg, const SurfaceNoiseParams& params);

/// σ̂ of `points` (N×3) as above, in the points' units. A point whose neighbourhood is
/// degenerate for the fit (collinear, or repeated points) gives no sample; 0 if none does.
/// `typical`, when given (N flags, from compute_average_spacing), limits the samples to the
/// flagged points, so that a far cluster much denser or sparser than the cloud does not move
/// the median.
/// Throws dfnf::Error if N ≤ k, k < 7, fine_k is neither 0 nor at least 7, fine_ratio ≤ 0, fine_slope < 0,
/// refinements < 0, height_span ≤ 0 or max_samples = 0.
double estimate_surface_noise(const Points& points, const SurfaceNoiseParams& params = {},
                              const std::vector<uint8_t>* typical = nullptr);

/// The pieces of estimate_surface_noise, for a run that holds the cloud in parts (tiles). The
/// sampled points are the typical ones among every surface_noise_stride()-th, counted in input
/// order; each pass takes the median of the samples ≥ 0 of all of them.
///   - surface_noise_samples: s_p of the points `rows` of `points` (indexed by `tree`), in that
///     order, by the k-nearest fit when `height` ≤ 0, else by the cylinder of that half-height
///     (the next pass's height is height_span × the σ̂ before); −1 for a degenerate fit.
///     `reaches` receives per row the distance its fit looked at (∞ where the points hold too
///     few): a part holding every point within a row's reach of it gives that row the whole
///     cloud's sample;
///   - surface_noise_from_median: σ̂ from the median sample.
size_t surface_noise_stride(size_t points, const SurfaceNoiseParams& params);
std::vector<double> surface_noise_samples(const Points& points, const KdTree& tree, const std::vector<size_t>& rows,
                                          const SurfaceNoiseParams& params, double height,
                                          std::vector<double>* reaches = nullptr);
double surface_noise_from_median(double median, int k);

}  // namespace dfnf
