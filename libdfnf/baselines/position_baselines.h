#pragma once
/// \file
/// Classical point cloud filters, the paper's Table 2 baselines, and the Lu 2018 update driven
/// by classical normals. Neighbourhoods are neighbour counts or multiples of r_avg (see
/// normal_baselines.h). Every method has its own parameters; configs/baselines.yaml sets them
/// (baselines/baseline_config.h) and docs/baselines.md says how they were tuned. Defaults:
///   - jet smoothing (CGAL jet_smooth_point_set): project onto a degree-2 jet fitted to
///     k = 100 neighbours;
///   - bilateral (CGAL bilateral_smooth_point_set, Huang 2013): from PCA normals (k = 100),
///     3 calls (one call is one iteration) with k = 60 and a sharpness angle of 25°;
///   - WLOP (CGAL wlop_simplify_and_regularize_point_set, Huang 2009): all points kept
///     (select 100 %), neighbour radius 4·r_avg, 35 iterations. Its output order does not
///     follow the input, so only position metrics apply to it. Not CGAL's default radius,
///     8·r_avg, which is too wide for these clouds (docs/tuning/position_baselines.md);
///   - "pca+update" and "bf+update": κ = `rounds` times, estimate PCA or BF normals on the
///     current cloud, then the position update (filter/position_update.h, with its normal and
///     sheet weights); the final normals are estimated once more on the filtered cloud;
///   - "pca+lu2018": the same with the paper's plain update (Lu et al. 2018: no normal or sheet
///     weights), PCA normals with k = 100, k = 20, 10 iterations, one round.
#include <functional>
#include <string>
#include <vector>

#include "baselines/normal_baselines.h"
#include "filter/position_update.h"

namespace dfnf {

struct JetSmoothParams {
  int k = 100;
  int degree = 2;
};
struct BilateralSmoothParams {
  int k = 60;
  double sharpness_deg = 25.0;
  int iterations = 3;
  PcaNormalParams initial;  ///< the normals CGAL starts from
};
struct WlopParams {
  double radius = 4.0;  ///< × r_avg
  int iterations = 35;
};
/// "pca+update": PCA normals driving dfnf's weighted position update.
struct PcaUpdateParams {
  PcaNormalParams normals;
  PositionUpdateParams update;
  int rounds = 6;  ///< κ
};
/// "bf+update": bilateral normals driving dfnf's weighted position update.
struct BfUpdateParams {
  BilateralNormalParams normals;
  PositionUpdateParams update;
  int rounds = 6;  ///< κ
};
/// The paper's unweighted update: PositionUpdateParams with normal_sigma = sheet_scale = 0.
struct PlainUpdateParams {
  int k = 20;
  int iterations = 10;
};
/// "pca+lu2018": PCA normals driving the plain update.
struct Lu2018Params {
  PcaNormalParams normals;
  PlainUpdateParams update;
  int rounds = 1;  ///< κ
};

struct PositionBaselineParams {
  JetSmoothParams jet;
  BilateralSmoothParams bilateral;
  WlopParams wlop;
  PcaUpdateParams pca_update;
  BfUpdateParams bf_update;
  Lu2018Params lu2018;
  int threads = 0;
};

/// A filter's output: positions, and normals when the method has them (empty for WLOP and jet
/// smoothing). `keeps_order` is false when row i is not input point i.
struct FilteredCloud {
  Points points;
  Normals normals;
  bool keeps_order = true;
};

/// "jet-smooth", "bilateral", "wlop", "pca+update", "bf+update", "pca+lu2018".
const std::vector<std::string>& position_baseline_names();

/// Whether `method` is update-driven: κ rounds of estimating normals and moving the points.
bool is_update_filter(const std::string& method);

/// κ rounds of: normals = estimate(points); update_positions(points, normals). Returns the
/// normals estimated on the final cloud. `on_iteration(i, points, normals)` sees each round's
/// input normals and output points.
using NormalEstimator = std::function<Normals(const Points&)>;
using UpdateCallback = std::function<void(int iteration, const Points& points, const Normals& normals)>;
Normals filter_with_normals(Points& points, const NormalEstimator& estimate, int iterations,
                            const PositionUpdateParams& update, const UpdateCallback& on_iteration = {});

/// Runs the named filter on `points` (N×3). Update-driven filters call `on_iteration` after
/// each round (the others never do). Throws dfnf::Error for an unknown name, a too-small cloud
/// or a count below 1.
FilteredCloud run_position_baseline(const std::string& method, const Points& points,
                                    const PositionBaselineParams& params = {}, const UpdateCallback& on_iteration = {});

// CGAL (cgal_filters.cpp). `normals` are the initial normals (unoriented) and are updated.
Points jet_smooth(const Points& points, const JetSmoothParams& params);
Points bilateral_smooth(const Points& points, Normals& normals, const BilateralSmoothParams& params);
Points wlop(const Points& points, double r_avg, const WlopParams& params);

}  // namespace dfnf
