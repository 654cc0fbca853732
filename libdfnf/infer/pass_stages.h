#pragma once
/// \file
/// The stages of one inference pass (infer/point_cloud_filter.h, steps 2-5) over a set of rows
/// of a cloud, so that a whole cloud (estimate_normals) and a tile with its halo (infer/
/// tiled_filter.h) run the same code. Each stage reads the whole `cloud` (the tile with its
/// halo) and writes only the entries of `rows` (every point when null) of arrays sized to it.
/// What a row's answer depends on lies within these distances of it:
///   - classify_points: the map radius r (5·r_avg);
///   - estimate_point_normals: r + r_avg (the centre moves by ϖ·r_avg ≤ r_avg), and the scores
///     within the patch radius r;
///   - vote_point_normals: max(R_v, R_f)·r_avg.
/// A row's answers do not depend on the other rows, nor on params.batch_size: a lone map is run
/// in a batch of two, since LibTorch rounds a batch of one otherwise.
#include <functional>
#include <string>
#include <vector>

#include "core/types.h"
#include "infer/inference_params.h"
#include "patch/height_map.h"

namespace dfnf {

struct ModelSet;
struct PassResult;
struct StageTimes;
class KdTree;

/// The height maps each of the three models was trained on, over one cloud.
struct PassMaps {
  PassMaps(const Points& cloud, const KdTree& tree, double r_avg, const ModelSet& models, int threads);
  HeightMapGenerator classifier, feature, nonfeature;
};

/// After every batch of maps: the maps done so far and all the stage will make.
using BatchCallback = std::function<void(size_t done, size_t total)>;

/// pass.scores (ϖ) and pass.feature (ϖ > threshold) of `rows`; both are resized to the cloud.
void classify_points(const PassMaps& maps, ModelSet& models, const InferenceParams& params, double threshold,
                     const std::vector<size_t>* rows, PassResult& pass, StageTimes& times,
                     const BatchCallback& on_batch = {});

/// Steps 4-5 before voting, for `rows`: pass.centers, and the nets' pass.normals,
/// pass.secondary, pass.membership, resized to the cloud; `plain` gets the non-feature net's
/// normal of every row when params asks for the voting fallback. Needs pass.scores and
/// pass.feature of every point within the patch radius of a row.
void estimate_point_normals(const Points& cloud, const KdTree& tree, const PassMaps& maps, ModelSet& models,
                            const InferenceParams& params, double r_avg, const std::vector<size_t>* rows, PassResult& pass,
                            Normals& plain, StageTimes& times, const BatchCallback& on_batch = {});

/// The last word on the normals of `rows`: plane voting with σ̂ = `plane_noise` (or, with
/// voting off, the nets' normals, hedged by expected_angle_minimizer). Reads pass.normals of
/// every point (the nets'), and writes pass.sharp and the reported pass.normals of the rows.
void vote_point_normals(const Points& cloud, const KdTree& tree, double r_avg, double plane_noise,
                        const InferenceParams& params, const std::vector<size_t>* rows, const Normals& plain,
                        PassResult& pass, StageTimes& times);

/// Throws dfnf::Error unless κ ≥ 1 and, when adaptive, max_shift, stop_shift, total_shift and
/// full_update_noise are 0 or positive: the checks that the whole-cloud and the tiled filter share.
void check_pass_params(const InferenceParams& params);

/// The position update's neighbours for a cloud of noise `noise` and spacing `r_avg`
/// (InferenceParams::full_update_noise): update.k when adaptive filtering is off, full_update_noise
/// is 0 or noise ≥ full_update_noise·r_avg; else round(update.k·noise / (full_update_noise·r_avg)),
/// at least kMinAdaptiveUpdateK (and never above update.k).
int noise_adapted_update_k(const InferenceParams& params, double noise, double r_avg);

/// Why adaptive filtering ends after pass `iteration` of at most `passes`, or "" if it goes on:
/// `travelled` > 0 (the RMS distance from the input, past total_shift × `noise`, before it was
/// scaled back), `moved` (this pass's RMS move) under stop_shift × `noise`, or the last pass.
std::string adaptive_stop_reason(const InferenceParams& params, int iteration, int passes, double moved, double travelled,
                                 double noise);

/// The perturbed centres of step 4: p̃_i for feature points, p_i for the others, for `rows`
/// (entries of other points are p_i). `neighbors_radius` is the patch radius; `scores` are ϖ;
/// `cloud` is not changed.
Points perturbed_centers(const Points& cloud, const std::vector<float>& scores, const std::vector<uint8_t>& feature,
                         double r_avg, double neighbors_radius, int threads = 0, const std::vector<size_t>* rows = nullptr);

}  // namespace dfnf
