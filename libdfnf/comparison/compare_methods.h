#pragma once
/// \file
/// dfnf and the classical baselines on one noisy cloud, side by side, in one process, scored
/// against the same ground truth (the paper's Tables 1 and 2; issue 4's protocols):
///   - "normals": every estimator on the noisy input, one pass (dfnf with normals only);
///     normals are scored at the noisy positions;
///   - "filter": every filter on the noisy input. The update-driven baselines (pca+update,
///     bf+update, pca+lu2018) take their update and κ from `baselines` (configs/baselines.yaml);
///     dfnf, the oracle and the floor share the inference's. Their final normals are estimated
///     once more on their own filtered cloud and scored there (Table 1's second protocol);
///   - "oracle": the same update driven by the surface-GT normals at the current positions;
///     "floor": the oracle started from the clean samples, the update's own drift;
///   - "exact-surface" (with the oracle): the normal of the mesh triangle nearest to each point,
///     under "normals" at the noisy input, under "filter" at dfnf's filtered cloud. It is what a
///     perfect estimator of the true surface scores against the sample-based surface GT.
/// Update-driven filters also record MSAE (of the normals each round used, at the positions they
/// were estimated at) and RMSE/Chamfer (after the round) per iteration.
#include <functional>
#include <string>
#include <vector>

#include "baselines/baseline_config.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "metrics/evaluate_result.h"

namespace dfnf {

struct ComparisonParams {
  std::vector<std::string> normal_methods{"pca", "jet", "vcm", "bf"};
  std::vector<std::string> filter_methods{"jet-smooth", "bilateral", "wlop", "pca+update", "bf+update", "pca+lu2018"};
  bool dfnf = true;    ///< needs models
  bool oracle = true;  ///< also runs "floor" and "exact-surface"
  bool outlier_step = false;  ///< dfnf flags statistical outliers first (dfnf-infer --outliers)
  InferenceParams inference;  ///< its `update` and `iterations` drive dfnf, the oracle and the floor
  BaselineConfig baselines;   ///< every classical method's parameters
  int threads = 0;
};

struct IterationScore {
  int iteration = 0;
  double msae = 0;  ///< surface GT, of the normals that round used; < 0 when not scored (oracle)
  double rmse_e3 = 0, chamfer_e5 = 0;
};

struct MethodScore {
  std::string method;
  std::string protocol;  ///< "normals" or "filter"
  std::string configuration;  ///< a baseline's name with its parameters (describe_baseline.h); empty for the others
  EvaluationReport report;
  double seconds = 0;
  std::vector<IterationScore> iterations;
};

struct CloudComparison {
  std::string mesh;
  double level = 0;
  size_t points = 0;
  double outliers = 0;    ///< share of displaced points (noise/outliers.h)
  EvaluationReport input;  ///< the noisy input, positions only
  std::vector<MethodScore> methods;

  /// The score of (method, protocol), or null.
  const MethodScore* find(const std::string& method, const std::string& protocol) const;
};

/// Each method's output cloud, as it was scored: `normals` may be empty, `labels` null.
using ResultCallback = std::function<void(const MethodScore& score, const Points& points, const Normals& normals,
                                          const std::vector<uint8_t>* labels)>;

/// `input` is the cloud every method starts from (the scorer's noisy cloud, or a corrupted copy
/// of it with the same point order). `models` may be null when params.dfnf is false.
/// `on_method(name)` before each method runs; `on_result` after each, with its cloud.
CloudComparison compare_methods(const ResultScorer& scorer, const Points& input, ModelSet* models,
                                const ComparisonParams& params, const std::function<void(const std::string&)>& on_method = {},
                                const ResultCallback& on_result = {});

/// One JSON object per line (JSON Lines).
std::string comparison_json(const CloudComparison& comparison);

}  // namespace dfnf
