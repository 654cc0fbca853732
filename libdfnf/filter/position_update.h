#pragma once
/// \file
/// The position update of Lu et al. 2018 (paper §7): points move to agree with their normals.
///
///   p_i ← p_i + α_i Σ_{k∈N_i} w_ik (p_k − p_i)(n_k n_kᵀ + n_i n_iᵀ),   α_i = 1 / (3 Σ_k w_ik)
///
/// (the paper's nᵀn is the outer product). N_i is the k nearest neighbours of p_i in the
/// current cloud, found once per call (the paper holds neighbourhoods fixed within an update).
/// With every w_ik = 1 this is the paper's update, with α_i = 1/(3|N_i|). dfnf weights:
///   - normal weights exp(−(1 − (n_i·n_k)²)/σ_n²) = exp(−sin²θ/σ_n²): a point near a crease is
///     not pulled towards the other face's plane;
///   - sheet weights (beyond the paper) exp(−((n_i·d)² + (n_k·d)²)/(2σ_d²)), d = p_k − p_i,
///     relative to the point's nearest such neighbour, σ_d = max(sheet_scale·σ̂, min_sheet·ρ):
///     the two walls of a thin part have parallel normals, which the normal weight cannot tell
///     apart. σ̂ (the noise along the normals: the median over points of the median |n_i·d|
///     over their neighbours, / 0.954) and ρ (the mean neighbour distance) are measured per
///     call, so a filtered cloud gets a tighter σ_d than a noisy one.
///
/// The measurements behind the defaults: docs/tuning/position_update.md.
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct PositionUpdateParams {
  int k = 20;              ///< neighbours per point
  int iterations = 10;     ///< updates per call, with neighbourhoods found once
  double normal_sigma = 0.35;  ///< σ_n; 0 = the paper's unweighted update
  double sheet_scale = 2.0;    ///< σ_d = max(this × σ̂, min_sheet × ρ); 0 = no sheet weight
  double min_sheet = 0.1;      ///< × ρ, the mean neighbour distance
  int threads = 0;             ///< 0 = all cores; the result does not depend on it
};

/// The noise along the normals, σ̂, and the spacing ρ, as the sheet weights measure them.
struct NormalNoise {
  double sigma = 0;    ///< σ̂: the median over points of the median |n_i·(p_k − p_i)| over the k nearest, / 0.954
  double spacing = 0;  ///< ρ: the mean distance to the k nearest neighbours
};

/// σ̂ and ρ of `points` with unit `normals` (unoriented) over k nearest neighbours. For
/// Gaussian noise of σ along the normal of a plane, σ̂ → σ; on an exact plane it is 0; on clean
/// samples of a curved surface it is the sag of a k-neighbourhood (≈ ρ²/R at radius R). Throws
/// dfnf::Error if the sizes differ or N ≤ k.
NormalNoise estimate_normal_noise(const Points& points, const Normals& normals, int k = 20, int threads = 0);

/// Moves `points` (N×3) in place; `normals` N×3 unit (unoriented). The index of every point
/// is kept. `typical`, when given (N flags, from compute_average_spacing), limits the medians
/// and means of the sheet weights' σ̂ and ρ to the flagged points, so that a far cluster sets
/// neither. Throws dfnf::Error if the sizes differ or N ≤ k.
void update_positions(Points& points, const Normals& normals, const PositionUpdateParams& params = {},
                      const std::vector<uint8_t>* typical = nullptr);

/// The pieces of update_positions, for a run that holds the cloud in parts (tiles):
///   - nearest_neighbor_table: the k nearest other points of every point, k per point, nearest
///     first (a point with fewer gets itself in the spare slots);
///   - normal_noise_samples: per point of `rows` (every point when null), in that order, the
///     median |n_i·(p_k − p_i)| over its neighbours (σ̂ is their median / kMedianOffsetPerSigma)
///     and its mean neighbour distance (ρ is their mean);
///   - update_positions_given_noise: update_positions with that table and σ̂, ρ given.
/// A point's new position depends on the points within `iterations` hops of the table.
std::vector<uint32_t> nearest_neighbor_table(const Points& points, int k, int threads = 0);
struct NormalNoiseSamples {
  std::vector<double> offsets, spacings;
};
NormalNoiseSamples normal_noise_samples(const Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                                        int k, const std::vector<size_t>* rows, int threads = 0);
constexpr double kMedianOffsetPerSigma = 0.954;
void update_positions_given_noise(Points& points, const Normals& normals, const std::vector<uint32_t>& neighbors,
                                  const NormalNoise& noise, const PositionUpdateParams& params = {});

/// A point that is no one's neighbour (an outlier) moved onto the planes of its `neighbors`
/// (their positions and unit normals, nearest first): `iterations` times
/// p ← p + mean_j n_j n_jᵀ (q_j − p), summed in the given order. p itself for no neighbours.
Vec3 project_onto_planes(Vec3 p, const Points& neighbors, const Normals& normals, int iterations);

}  // namespace dfnf
