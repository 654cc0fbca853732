#pragma once
/// \file
/// The position update of Lu et al. 2018 (paper §7): points move to agree with their normals.
///
///   p_i ← p_i + α_i Σ_{k∈N_i} w_ik (p_k − p_i)(n_k n_kᵀ + n_i n_iᵀ),   α_i = 1 / (3 Σ_k w_ik)
///
/// (the paper's nᵀn is the outer product). With every w_ik = 1 this is the paper's update with
/// α_i = 1/(3|N_i|). N_i is the k nearest neighbours of p_i in the current cloud, found once
/// per call (the paper holds neighbourhoods fixed within an update).
///
/// Normal weights: w_ik = exp(−(1 − (n_i·n_k)²) / σ_n²) when σ_n > 0. The plain update pulls a
/// point near a crease towards the other face's plane, so that even noise-free points with
/// exact normals drift (RMSE/D ≈ 1.9e-3 measured for k = 20 and 10 iterations); a neighbour
/// whose normal differs by θ weighs exp(−sin²θ/σ_n²), so across a 90° crease it counts for
/// nothing while on a smooth surface neighbours keep weight ≈ 1. Normals are unoriented.
///
/// Measured on fandisk (20,000 samples, exact face normals, k = 20, 10 iterations; RMSE to the
/// surface / D): noise-free input drifts to 1.12e-3 with the plain update and 0.077e-3 with
/// σ_n = 0.35 (0.059e-3 at 0.2, 0.13e-3 at 0.5); at 1 % noise both end near 2.7e-3. Larger k
/// hurts on curved parts (k = 50: 0.36e-3 noise-free, 2.95e-3 at 1 %).
#include "core/types.h"

namespace dfnf {

struct PositionUpdateParams {
  int k = 20;              ///< neighbours per point
  int iterations = 10;     ///< updates per call, with neighbourhoods found once
  double normal_sigma = 0.35;  ///< σ_n; 0 = the paper's unweighted update
  int threads = 0;
};

/// Moves `points` (N×3) in place; `normals` N×3 unit (unoriented). The index of every point
/// is kept. Throws dfnf::Error if the sizes differ or N ≤ k.
void update_positions(Points& points, const Normals& normals, const PositionUpdateParams& params = {});

}  // namespace dfnf
