#pragma once
/// \file
/// Plane voting: a robust last word on each point's normal (dfnf's step beyond the paper).
///
/// Near a sharp edge a point's normal must be the normal of the face the point lies on; the
/// networks and the two-plane fit sometimes pick the other face, or give a normal of no face.
/// Voting asks the neighbourhood instead. Every current normal c in the R_v-ball about p is a
/// candidate plane, placed at the mean offset δ_c of the neighbours that agree with it, and
/// scores
///
///   S(c) = Σ_j exp(−‖p_j − p‖²/R_v²) · exp(−(1 − (n_j·c)²)/σ_n²) · exp(−(c·(p_j − p) − δ_c)²/τ²) · exp(−δ_c²/τ²)
///
/// (the voter's distance, its normal's agreement, its distance to the plane, the plane's
/// distance to p), with τ = tolerance_scale × the cloud's noise scale σ̂ (estimate_plane_noise),
/// measured once per call so that one step serves a noisy and a filtered cloud. The winner is
/// refitted by weighted PCA of its supporters within R_f, in fit_iterations reweighted steps.
///
/// Near an edge the winner is weighed against the rival face (the best-supported candidate
/// rival_angle or more away, refitted alike): the sharp normal, which drives the position update, is
/// the face whose half plane is nearer to p, when the rival's vote scores at least
/// credible_rival × the winner's. The hedged normal turns the likelier face towards the other by
/// min(q, 1 − q) of the angle between them, the minimiser of the expected squared angle, with
///
///   q = ½·erfc((d_r − d_w) / (√2·s)) · S_r / (S_r + k),
///
/// d_w, d_r p's distances to the two half planes, s = edge_scale × the tangential spacing
/// √(r_avg² − 2σ̂²) (at least r_avg/2), S_r the rival's support and k = stray_scale × σ̂/r_avg.
/// A cloud with σ̂ below exact_noise × r_avg is not hedged.
///
/// The grids behind every default: docs/tuning/normal_voting.md.
#include <cstdint>
#include <vector>

#include "core/types.h"
#include "geometry/kd_tree.h"

namespace dfnf {

struct NormalVotingParams {
  double radius = 2.0;           ///< R_v, × r_avg: the candidates, the voters and their spatial scale
  double fit_radius = 5.0;       ///< R_f, × r_avg: the refit's ball and spatial scale
  double fit_normal_sigma = 0.7; ///< the refit's normal agreement, against the refitted normal
  int fit_iterations = 3;        ///< reweighted PCA steps of the refit
  double min_fit_weight = 3.0;   ///< a refit whose supporters weigh less in total keeps the candidate's normal
  double rival_angle = 30.0;     ///< degrees, in (0, 90): candidates this far from the winner are another face
  double normal_sigma = 0.35;    ///< σ_n, as in the position update
  double tolerance_scale = 3.5;  ///< τ = this × the estimated noise scale σ̂
  double min_tolerance = 0.2;    ///< τ ≥ this × r_avg (a noise-free cloud still needs a band)
  double edge_scale = 0.4;       ///< s, × the tangential spacing: the blur of which face is nearer
  double stray_scale = 2.0;      ///< k = this × σ̂/r_avg: a rival's support is discounted by S/(S + k)
  double credible_rival = 0.5;   ///< a rival scoring below this × the winner's vote neither takes p nor passes q = ½
  double second_face = 0.7;      ///< the fallback's test: a rival whose plane scores this × the winner's is a second face
  double exact_noise = 0.01;     ///< σ̂ below this × r_avg: the points are exact samples, nothing is hedged
  int threads = 0;
};

/// The noise scale σ̂ of `points` (N×3) about their unit `normals` (N×3): 1.4826 × the median
/// over points of the distance, along p's normal, from p to the weighted centroid of its
/// R_v-ball. `tree` indexes `points`; r_avg > 0. `typical`, when given (N flags, from
/// compute_average_spacing), limits the median to the flagged points, so that a far dense
/// cluster's near-zero distances do not lower it. Returns 0 for an empty cloud or when no point
/// is flagged; throws nothing.
double estimate_plane_noise(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                            const NormalVotingParams& params = {}, const std::vector<uint8_t>* typical = nullptr);

/// Replaces every normals[i] (the sharp normal) by the voted, refitted normal.
///   - points, normals: N×3; normals unit, unoriented; `tree` indexes `points`; r_avg > 0;
///   - typical: null or N flags, the points whose median sets σ̂ (see estimate_plane_noise);
///   - hedged: when given, resized to N×3 and filled with the hedged normals;
///   - no_rival_normals: when given (N×3), a point whose ball holds no second face (no
///     candidate rival_angle or more from the winner whose plane scores second_face × the winner's)
///     takes (*no_rival_normals)[i] as both its sharp and its hedged normal: on a smooth or
///     flat stretch a plane refit has nothing to decide and, on a curved surface, is biased
///     by the curvature.
/// Every vote sees the input normals, so the result does not depend on the order or the thread
/// count. Normals stay unit and unoriented. Throws nothing; the sizes are the caller's to keep.
void vote_normals(const Points& points, const KdTree& tree, double r_avg, Normals& normals,
                  const std::vector<uint8_t>* typical = nullptr, const NormalVotingParams& params = {},
                  Normals* hedged = nullptr, const Normals* no_rival_normals = nullptr);

/// The pieces of the two calls above, for a run that holds the cloud in parts (tiles). A part
/// that holds every point within max(R_v, R_f)·r_avg of its rows gives them the whole cloud's
/// answers.
///   - plane_noise_distances: the distances whose median, × 1.4826, is σ̂, of the points `rows`
///     (every point when null), in that order;
///   - vote_normals_given_noise: vote_normals with σ̂ = `noise`, replacing (and hedging) only
///     the normals of `rows` (every point when null); every vote still sees all input normals.
std::vector<double> plane_noise_distances(const Points& points, const Normals& normals, const KdTree& tree, double r_avg,
                                          const NormalVotingParams& params, const std::vector<size_t>* rows);
constexpr double kPlaneNoisePerMedian = 1.4826;
void vote_normals_given_noise(const Points& points, const KdTree& tree, double r_avg, double noise, Normals& normals,
                              const std::vector<size_t>* rows, const NormalVotingParams& params = {},
                              Normals* hedged = nullptr, const Normals* no_rival_normals = nullptr);

}  // namespace dfnf
