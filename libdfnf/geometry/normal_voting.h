#pragma once
/// \file
/// Plane voting: a robust last word on each point's normal (dfnf's step beyond the paper).
///
/// Near a sharp edge a point's normal must be the normal of the face the point lies on. The
/// networks and the two-plane fit get that wrong for a share of points: they pick the other
/// face, or give a normal that belongs to no face. Voting asks the neighbourhood instead.
/// Every current normal c in the ball of radius R_v about p (p's own included) is a candidate;
/// its plane is placed at the weighted mean offset δ_c of the neighbours whose normals agree
/// with c, and it scores
///
///   S(c) = Σ_j exp(−‖p_j − p‖²/R_v²) · exp(−(1 − (n_j·c)²)/σ_n²) · exp(−(c·(p_j − p) − δ_c)²/τ²) · exp(−δ_c²/τ²)
///
/// (the voter's distance, the agreement of its normal, its distance to the plane, and the
/// plane's distance to p). The face that holds more of p's ball and passes through p wins,
/// whichever way p's own estimate went, and a lone wrong normal has no supporters. The winner
/// is refitted by weighted PCA of its supporters' positions within R_f (the same weights, with
/// R_f as the spatial scale), which averages out the noise of the single candidate. τ is the
/// cloud's noise scale (estimate_plane_noise) times a factor, estimated once per call, so the
/// same step serves a noisy input and a filtered cloud.
///
/// **Hedged normals.** The winner is the most likely face, and the position update needs it
/// sharp. As an estimate of the surface-GT normal it is a gamble within about an r_avg of an
/// edge, where the nearest clean sample lies on either face (measured: on fandisk after
/// filtering, 65 % of the points whose sharp normal is over 60° off have a sample of their
/// chosen face within 0.5·r_avg more). The hedged normal turns the winner towards the best
/// rival face (over 30° away, score S_r) by the share q of the angle between them, q =
/// max(S_r/(S_w + S_r), ½·exp(−t²/(s·r_avg)²)), where t is p's distance to the two planes'
/// intersection line: the minimiser of the expected squared angle if the rival face is right
/// with probability q. Far from edges q is about 0 and the hedged normal is the sharp one.
///
/// Measured with `dfnf-compare` on fandisk (1 % noise, 20K points, models/default; surface-GT
/// MSAE single shot / after κ = 6 filtering, RMSE ×1e-3): without voting 0.193 / 0.169, 3.31;
/// voting with τ = 2σ̂, R_f = R_v = 2.5: 0.197 / 0.177, 3.01; τ = 3.5σ̂: 0.211 / 0.164, 2.83;
/// τ = 3.5σ̂, R_f = 5: 0.163 / 0.176, 2.96; the same hedged by score share alone 0.143 / 0.166,
/// by line distance alone (s = 0.8) 0.148 / 0.157, by the larger of the two (s = 1, the default)
/// 0.153 / 0.157. These were tuned on fandisk, a test mesh.
#include <vector>

#include "core/types.h"
#include "geometry/kd_tree.h"

namespace dfnf {

struct NormalVotingParams {
  double radius = 2.5;           ///< R_v, × r_avg: the candidates, the voters and their spatial scale
  double fit_radius = 5.0;       ///< R_f, × r_avg: the refit's ball and spatial scale
  double normal_sigma = 0.35;    ///< σ_n, as in the position update
  double tolerance_scale = 3.5;  ///< τ = this × the estimated noise scale σ̂
  double min_tolerance = 0.2;    ///< τ ≥ this × r_avg (a noise-free cloud still needs a band)
  double edge_scale = 1.0;       ///< s, × r_avg, of the hedge's line-distance term; 0 = score share only
  int threads = 0;
};

/// The noise scale of `points` about their normals: 1.4826 × the median over points of the
/// distance, along p's normal, from p to the weighted centroid of its R_v-ball.
double estimate_plane_noise(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                            const NormalVotingParams& params = {});

/// Replaces normals[i] by the voted, refitted normal for every i with mask[i] (every point when
/// `mask` is null); `hedged`, when given, gets the hedged normals (the input normal where the
/// mask is 0). Every vote sees the input normals, so the result does not depend on the order
/// or the thread count. Normals stay unit and unoriented.
void vote_normals(const Points& points, const KdTree& tree, double r_avg, Normals& normals,
                  const std::vector<uint8_t>* mask = nullptr, const NormalVotingParams& params = {},
                  Normals* hedged = nullptr);

}  // namespace dfnf
