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
///
/// Sheet weights (dfnf's step beyond the paper): w_ik is also scaled by
/// exp(−((n_i·d)² + (n_k·d)²) / (2σ_d²)), d = p_k − p_i, relative to the point's nearest such
/// neighbour. The two walls of a thin part have parallel normals, so the normal weight lets each
/// pull the other in: couplingdown's noise-free floor was 3.08e-3 with exact normals. σ_d =
/// max(sheet_scale·σ̂, min_sheet·ρ), σ̂ the noise along the normals (the median over points of
/// the median |n_i·d| over their neighbours, / 0.954: a far sheet holding fewer than half the
/// neighbours does not count) and ρ the mean neighbour distance, both measured per call, so a
/// filtered cloud gets a tighter σ_d than a noisy one.
/// Chosen on training meshes (anchor, cheese, oblong, mpi at 1 %, seed 7; `dfnf-compare --no-dfnf
/// --normals pca --filters pca+update`), mean RMSE ×1e-3 of PCA+update / oracle / floor:
/// no sheet weight 6.519 / 3.165 / 1.877; σ_d = max(3σ̂, 0.5ρ) 6.245 / 2.463 / 0.597;
/// max(2σ̂, 0.5ρ) 6.185 / 2.271 / 0.597; max(2σ̂, 0.25ρ) 5.762 / 2.181 / 0.435;
/// max(1.5σ̂, 0.25ρ) 5.627 / 2.084 / 0.377; max(2σ̂, 0.1ρ) (the default) 5.168 / 2.288 / 0.388.
/// The default has the lowest PCA+update RMSE and the lowest floors (anchor 0.094e-3, oblong
/// 0.081e-3, mpi 0.028e-3; cheese 1.35e-3, above 0.3e-3 with every setting). On the test
/// meshes, checked after the choice: couplingdown 0.204e-3, joint 0.148e-3.
#include "core/types.h"

namespace dfnf {

struct PositionUpdateParams {
  int k = 20;              ///< neighbours per point
  int iterations = 10;     ///< updates per call, with neighbourhoods found once
  double normal_sigma = 0.35;  ///< σ_n; 0 = the paper's unweighted update
  double sheet_scale = 2.0;    ///< σ_d = max(this × σ̂, min_sheet × ρ); 0 = no sheet weight
  double min_sheet = 0.1;      ///< × ρ, the mean neighbour distance
  int threads = 0;
};

/// Moves `points` (N×3) in place; `normals` N×3 unit (unoriented). The index of every point
/// is kept. Throws dfnf::Error if the sizes differ or N ≤ k.
void update_positions(Points& points, const Normals& normals, const PositionUpdateParams& params = {});

}  // namespace dfnf
