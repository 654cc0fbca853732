#include "infer/inference_config.h"

#include <fstream>
#include <sstream>

#include "core/config_node.h"
#include "core/error.h"
#include "io/input_file.h"

namespace dfnf {

namespace {

void require(bool ok, const ConfigNode& node, const char* key, const char* what) {
  if (!ok) throw Error(node.where(key) + " must be " + what);
}

}  // namespace

InferenceParams parse_inference_config(const std::string& yaml, const std::string& origin) {
  InferenceParams p;
  const ConfigNode root = ConfigNode::parse(yaml, origin);
  const ConfigNode in = root.section("inference");
  in.read("feature_threshold", p.feature_threshold);
  in.read("iterations", p.iterations);
  in.read("move_points", p.move_points);
  in.read("adaptive", p.adaptive);
  in.read("max_shift", p.max_shift);
  in.read("stop_shift", p.stop_shift);
  in.read("total_shift", p.total_shift);
  in.read("full_update_noise", p.full_update_noise);
  in.read("perturb", p.perturb);
  unsigned long batch = p.batch_size;
  in.read("batch_size", batch);
  p.batch_size = batch;
  in.read("vote", p.vote);
  in.read("hedge", p.hedge);
  in.read("no_rival_fallback", p.no_rival_fallback);
  in.read("threads", p.threads);
  require(p.feature_threshold >= 0, in, "feature_threshold", "0 (the classifier's own) or positive");
  require(p.iterations >= 1, in, "iterations", "at least 1");
  require(p.batch_size >= 1, in, "batch_size", "at least 1");
  require(p.max_shift >= 0, in, "max_shift", "0 or positive");
  require(p.stop_shift >= 0, in, "stop_shift", "0 or positive");
  require(p.total_shift >= 0, in, "total_shift", "0 (none) or positive");
  require(p.full_update_noise >= 0, in, "full_update_noise", "0 (update.k always) or positive");
  require(p.threads >= 0, in, "threads", "0 (all cores) or positive");

  const ConfigNode sp = root.section("spacing");
  sp.read("k", p.spacing.k);
  require(p.spacing.k >= 1, sp, "k", "at least 1");
  sp.read("band", p.spacing.band);
  require(p.spacing.band >= 1, sp, "band", "at least 1");

  NormalVotingParams& v = p.voting;
  const ConfigNode vo = root.section("voting");
  const std::pair<const char*, double*> positive[] = {
      {"radius", &v.radius},           {"fit_radius", &v.fit_radius},       {"fit_normal_sigma", &v.fit_normal_sigma},
      {"normal_sigma", &v.normal_sigma}, {"tolerance_scale", &v.tolerance_scale}, {"min_tolerance", &v.min_tolerance},
      {"edge_scale", &v.edge_scale},   {"stray_scale", &v.stray_scale}};
  for (const auto& [key, value] : positive) {
    vo.read(key, *value);
    require(*value > 0, vo, key, "positive");
  }
  vo.read("fit_iterations", v.fit_iterations);
  require(v.fit_iterations >= 0, vo, "fit_iterations", "0 or positive");
  vo.read("min_fit_weight", v.min_fit_weight);
  require(v.min_fit_weight >= 0, vo, "min_fit_weight", "0 or positive");
  vo.read("rival_angle", v.rival_angle);
  require(v.rival_angle > 0 && v.rival_angle < 90, vo, "rival_angle", "between 0 and 90 degrees");
  const std::pair<const char*, double*> shares[] = {
      {"credible_rival", &v.credible_rival}, {"second_face", &v.second_face}, {"exact_noise", &v.exact_noise}};
  for (const auto& [key, value] : shares) {
    vo.read(key, *value);
    require(*value >= 0 && *value <= 1, vo, key, "in [0, 1]");
  }

  const ConfigNode up = root.section("update");
  up.read("k", p.update.k);
  up.read("iterations", p.update.iterations);
  up.read("normal_sigma", p.update.normal_sigma);
  up.read("sheet_scale", p.update.sheet_scale);
  up.read("min_sheet", p.update.min_sheet);
  require(p.update.k >= 1, up, "k", "at least 1");
  require(p.update.iterations >= 1, up, "iterations", "at least 1");
  require(p.update.normal_sigma >= 0, up, "normal_sigma", "0 (unweighted) or positive");
  require(p.update.sheet_scale >= 0, up, "sheet_scale", "0 (no sheet weight) or positive");
  require(p.update.min_sheet >= 0, up, "min_sheet", "0 or positive");
  root.finish();
  return p;
}

InferenceParams load_inference_config(const std::string& path) {
  return parse_inference_config(read_text_file(path, "config file"), path);
}

}  // namespace dfnf
