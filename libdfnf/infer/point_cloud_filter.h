#pragma once
/// \file
/// dfnf inference (paper §6-7; docs/method.md). One pass:
///   1. r_avg and a kd-tree of the current cloud;
///   2. height maps of every point, 32×32 for the classifier → score ϖ;
///   3. feature set: ϖ > ϖ_t (the classifier's stored threshold unless one is given);
///   4. each feature point's map is remade about p̃ = p + ε·ν/‖ν‖, ε = ϖ·r_avg, where ν points
///      to the patch neighbour (within the map radius) with the lowest ϖ; p itself stays;
///   5. normals: the feature net's sharp normal at p̃ (an ordered net's dominant normal; a pair
///      net's likelier face, whose expected-angle minimiser is reported when voting is off),
///      the non-feature net's at p, mapped back to the world frame (n = E·n_local) and normalized; then, beyond
///      the paper, plane voting over every point (geometry/normal_voting.h), whose sharp normals
///      drive the update and whose hedged normals are reported;
///   6. unless normals only: the position update (filter/position_update.h).
/// filter_point_cloud() runs κ passes, then estimates the normals of the final positions.
/// Every stage runs in batches of batch_size maps, so memory is bounded by the batch, not by
/// N. No point is dropped or reordered.
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "infer/inference_params.h"
#include "infer/pass_stages.h"

namespace dfnf {

struct ModelSet;  // infer/model_set.h, which loads them (and needs LibTorch)

struct PassResult {
  Normals normals;             ///< N×3 unit: the reported normals (hedged near edges when params.hedge)
  Normals sharp;               ///< N×3 unit: the normals that drive the position update
  Normals secondary;           ///< N×3: the feature net's second normal at feature points, else 0
  /// N: the probability that a feature point lies on the face of its sharp normal, from a pair
  /// feature net (≥ ½); 1 for other points and for an ordered feature net.
  std::vector<float> membership;
  std::vector<float> scores;   ///< N, ϖ
  std::vector<uint8_t> feature;  ///< N, ϖ > threshold
  Points centers;              ///< N, the map centre used (p̃ for feature points, else p)
  double r_avg = 0;
  std::vector<uint8_t> typical;  ///< N: the points whose spacing set r_avg (compute_average_spacing)
  // Set by filter_point_cloud when points move:
  double noise = 0;            ///< σ̂ of the input (adaptive filtering; 0 otherwise)
  double moved = 0;            ///< RMS distance the typical points moved in this pass's update
  int update_k = 0;            ///< neighbours of this pass's position update (noise_adapted_update_k)
  std::string stopped;         ///< on the pass that ended adaptive filtering: why it stopped
};

/// One network's share of a run: the maps it was given and the seconds of its forward passes
/// alone (the maps' making excluded).
struct NetworkWork {
  size_t maps = 0;
  double seconds = 0;
};

/// Seconds per stage, summed over passes. `normals` includes `voting`; `classify` and
/// `normals` include their networks' forward passes, counted again in the NetworkWork fields.
struct StageTimes {
  double spacing = 0, classify = 0, perturb = 0, normals = 0, voting = 0, update = 0;
  NetworkWork classifier, feature, nonfeature;
};

/// The ϖ_t that `params` and `models` give (see InferenceParams::feature_threshold). Throws
/// dfnf::Error for a negative or NaN threshold.
double feature_threshold(const InferenceParams& params, const ModelSet& models);

/// The unit normal n minimising the expected squared angle p·∠(n, a)² + (1 − p)·∠(n, b)², for
/// unit `likelier` = a, `other` = b (unoriented: b's sign is taken nearer to a) and p in [0, 1]:
/// a turned towards b by (1 − p) of the angle between them. b = 0 returns a.
Vec3 expected_angle_minimizer(const Vec3& likelier, const Vec3& other, double p);

/// Progress within one estimate_normals(): the stage ("classify", "normals", "voting") and the
/// share of the call done, in [0, 1], after every batch of maps.
using StageCallback = std::function<void(const char* stage, double fraction)>;

/// Steps 1-5 on `cloud`. Throws dfnf::Error for a cloud too small for r_avg or a patch.
PassResult estimate_normals(const Points& cloud, ModelSet& models, const InferenceParams& params = {},
                            StageTimes* times = nullptr, const StageCallback& on_stage = {});

/// κ passes (or one, for normals only). `on_pass(iteration, cloud, pass)` after each one, with
/// the normals the pass estimated before it moved the points. When points move, the result is
/// one more estimate_normals on the final positions, so that its normals belong to them.
/// With params.adaptive, moves are capped at max_shift·σ̂ from the input and filtering stops
/// early after a pass that moved the points by less than stop_shift·σ̂ (RMS over the typical
/// points, PassResult::typical); the pass that ended it carries the reason in `stopped`.
///
/// Every point moves in every pass: holding near-edge points back in the first pass was measured
/// and dropped (docs/tuning/filtering_near_edges.md).
///
/// `on_progress(pass, passes, stage, fraction)` reports the share of pass `pass` of `passes`
/// done, after every batch of maps and around each update ("update"). When points move, the
/// last pass is the normals of the final positions, and `passes` drops to the pass after the
/// one that ended adaptive filtering early.
using PassCallback = std::function<void(int iteration, const Points& cloud, const PassResult& pass)>;
using ProgressCallback = std::function<void(int pass, int passes, const char* stage, double fraction)>;
PassResult filter_point_cloud(Points& cloud, ModelSet& models, const InferenceParams& params = {},
                              const PassCallback& on_pass = {}, StageTimes* times = nullptr,
                              const ProgressCallback& on_progress = {});

/// filter_point_cloud on the points whose `exclude` flag is 0 (statistical outliers, say), which
/// alone make up every neighbourhood. Excluded points take the normal of the nearest filtered
/// point, score 0 and feature 0; when points move, each excluded point is finally moved by the
/// update with its k nearest filtered points as neighbours, onto the filtered surface.
/// `cloud`, the callback's cloud and the result are full size, in input order.
PassResult filter_point_cloud_excluding(Points& cloud, const std::vector<uint8_t>& exclude, ModelSet& models,
                                        const InferenceParams& params = {}, const PassCallback& on_pass = {},
                                        StageTimes* times = nullptr, const ProgressCallback& on_progress = {});

}  // namespace dfnf
