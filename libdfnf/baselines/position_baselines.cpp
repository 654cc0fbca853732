#include "baselines/position_baselines.h"

#include "core/error.h"
#include "geometry/average_spacing.h"

namespace dfnf {

const std::vector<std::string>& position_baseline_names() {
  static const std::vector<std::string> names{"jet-smooth", "bilateral", "wlop", "pca+update", "bf+update", "pca+lu2018"};
  return names;
}

bool is_update_filter(const std::string& method) {
  return method == "pca+update" || method == "bf+update" || method == "pca+lu2018";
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

FilteredCloud run_position_baseline(const std::string& method, const Points& points, const PositionBaselineParams& params,
                                    const UpdateCallback& on_iteration) {
  const int threads = params.threads;
  FilteredCloud out;
  auto run_update = [&](const NormalEstimator& estimate, int rounds, PositionUpdateParams update) {
    update.threads = threads;
    out.points = points;
    out.normals = filter_with_normals(out.points, estimate, rounds, update, on_iteration);
  };
  if (method == "jet-smooth") {
    out.points = jet_smooth(points, params.jet);
  } else if (method == "bilateral") {
    out.normals = pca_normals(points, params.bilateral.initial, threads);
    out.points = bilateral_smooth(points, out.normals, params.bilateral);
  } else if (method == "wlop") {
    AverageSpacingParams spacing;
    spacing.threads = threads;
    out.points = wlop(points, compute_average_spacing(points, spacing), params.wlop);
    out.keeps_order = false;
  } else if (method == "pca+update") {
    const PcaUpdateParams& p = params.pca_update;
    run_update([&](const Points& current) { return pca_normals(current, p.normals, threads); }, p.rounds, p.update);
  } else if (method == "bf+update") {
    const BfUpdateParams& p = params.bf_update;
    AverageSpacingParams spacing;
    spacing.threads = threads;
    run_update(
        [&](const Points& current) {
          return bilateral_normals(current, compute_average_spacing(current, spacing), p.normals, threads);
        },
        p.rounds, p.update);
  } else if (method == "pca+lu2018") {
    const Lu2018Params& p = params.lu2018;
    PositionUpdateParams plain;
    plain.k = p.update.k;
    plain.iterations = p.update.iterations;
    plain.normal_sigma = 0;
    plain.sheet_scale = 0;
    run_update([&](const Points& current) { return pca_normals(current, p.normals, threads); }, p.rounds, plain);
  } else {
    throw Error("unknown position filter '" + method +
                "' (known: jet-smooth, bilateral, wlop, pca+update, bf+update, pca+lu2018)");
  }
  return out;
}

}  // namespace dfnf
