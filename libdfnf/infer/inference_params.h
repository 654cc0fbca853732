#pragma once
/// \file
/// The parameters of dfnf inference (infer/point_cloud_filter.h), without Torch, so that
/// configs and front ends can hold them. configs/infer.yaml mirrors them
/// (infer/inference_config.h).
#include <cstddef>

#include "filter/position_update.h"
#include "geometry/average_spacing.h"
#include "geometry/normal_voting.h"

namespace dfnf {

/// ϖ_t of the paper, used when neither the user nor the classifier's file gives one.
constexpr double kPaperFeatureThreshold = 0.85;

/// The fewest neighbours that the noise-adapted position update takes (full_update_noise).
constexpr int kMinAdaptiveUpdateK = 8;

struct InferenceParams {
  /// ϖ_t > 0 (1 or more: no feature points); 0: the threshold stored with the classifier
  /// (chosen on its validation meshes), else kPaperFeatureThreshold.
  double feature_threshold = 0;
  int iterations = 6;               ///< κ: the passes, or with `adaptive` the most of them
  bool move_points = true;          ///< false: normals only, one pass, positions untouched
  /// Noise-adaptive filtering: σ̂ is measured on the input, about quadric fits so that curvature
  /// is not read as noise (geometry/surface_noise.h); no point moves further than
  /// max_shift·σ̂ from where it started, filtering stops after a pass whose RMS move is below
  /// stop_shift·σ̂, or once the points are total_shift·σ̂ (RMS) from the input. A clean cloud
  /// (σ̂ ≈ 0) passes nearly untouched. false: κ full passes.
  bool adaptive = true;
  double max_shift = 6.0;           ///< × σ̂, the farthest a point may move in all (adaptive)
  double stop_shift = 0.25;         ///< × σ̂, a pass that moves points less ends filtering (adaptive)
  /// × σ̂, the RMS distance from the input at which filtering ends (adaptive): removing noise of
  /// σ along the normals moves the points by about σ (RMS), and moving them further erodes the
  /// surface. The pass that crosses it is scaled back onto it. 0 = no such budget.
  double total_shift = 1.0;
  /// × r_avg (adaptive): the position update takes update.k neighbours where σ̂ is this or more;
  /// on a quieter cloud, k falls in proportion to σ̂, to kMinAdaptiveUpdateK at the least. Each
  /// neighbour's tangent plane sags off the surface by the square of its distance times the
  /// curvature, which on a sparse or quiet cloud outweighs what more neighbours average out.
  /// 0 (the default) = update.k always; 0.8 suits sparse clouds of curved shapes and costs
  /// dense scans of flat-faced ones (docs/tuning/position_update.md).
  double full_update_noise = 0;
  bool perturb = true;              ///< step 4 (the paper's perturbation strategy)
  size_t batch_size = 1024;         ///< maps per network call
  bool vote = true;                 ///< plane voting over every point (geometry/normal_voting.h)
  bool hedge = true;                ///< report the hedged normals; false: the sharp ones that drive the update
  /// With voting: where a point's ball holds no second face, the non-feature net's normal at p,
  /// feature points included, instead of the plane refit (geometry/normal_voting.h).
  bool no_rival_fallback = true;
  NormalVotingParams voting;
  PositionUpdateParams update;
  AverageSpacingParams spacing;
  int threads = 0;
};

}  // namespace dfnf
