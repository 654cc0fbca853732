#include "baselines/position_baselines.h"

#include "core/error.h"
#include "geometry/average_spacing.h"

namespace dfnf {

const std::vector<std::string>& position_baseline_names() {
  static const std::vector<std::string> names{"jet-smooth", "bilateral", "wlop", "pca+update", "bf+update"};
  return names;
}

Normals filter_with_normals(Points& points, const NormalEstimator& estimate, int iterations,
                            const PositionUpdateParams& update, const UpdateCallback& on_iteration) {
  if (iterations < 1) throw Error("filter: iterations (kappa) must be at least 1");
  for (int iteration = 1; iteration <= iterations; ++iteration) {
    const Normals normals = estimate(points);
    update_positions(points, normals, update);
    if (on_iteration) on_iteration(iteration, points, normals);
  }
  return estimate(points);
}

FilteredCloud run_position_baseline(const std::string& method, const Points& points, const PositionBaselineParams& params) {
  FilteredCloud out;
  NormalBaselineParams normal_params = params.normals;
  normal_params.threads = params.threads;
  if (method == "jet-smooth") {
    out.points = jet_smooth(points, params.jet);
  } else if (method == "bilateral") {
    out.normals = pca_normals(points, normal_params.pca, params.threads);
    out.points = bilateral_smooth(points, out.normals, params.bilateral);
  } else if (method == "wlop") {
    AverageSpacingParams spacing;
    spacing.threads = params.threads;
    out.points = wlop(points, compute_average_spacing(points, spacing), params.wlop);
    out.keeps_order = false;
  } else if (method == "pca+update" || method == "bf+update") {
    const std::string normals = method == "pca+update" ? "pca" : "bf";
    PositionUpdateParams update = params.update;
    update.threads = params.threads;
    out.points = points;
    out.normals = filter_with_normals(
        out.points, [&](const Points& current) { return estimate_baseline_normals(normals, current, normal_params); },
        params.iterations, update);
  } else {
    throw Error("unknown position filter '" + method + "' (known: jet-smooth, bilateral, wlop, pca+update, bf+update)");
  }
  return out;
}

}  // namespace dfnf
