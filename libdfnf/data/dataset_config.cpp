#include "data/dataset_config.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/config_node.h"
#include "core/error.h"
#include "io/input_file.h"

namespace dfnf {

DatasetConfig load_dataset_config(const std::string& path) {
  DatasetConfig config;
  const ConfigNode root = ConfigNode::load(path);
  const ConfigNode d = root.section("dataset");
  d.read("meshes_dir", config.meshes_dir);
  d.read("split", config.split);
  d.read("output", config.output);
  d.read("noise_levels", config.noise_levels);
  d.read("seed", config.seed);
  d.read("ascii", config.ascii);
  d.read("threads", config.ground_truth.threads);
  d.read("rotate", config.ground_truth.rotate);
  const ConfigNode s = root.section("sampling");
  s.read("num_points", config.ground_truth.sampling.num_points);
  s.read("scan_viewpoints", config.ground_truth.scan.viewpoints);
  s.read("scan_distance", config.ground_truth.scan.distance);
  s.read("scan_max_incidence_deg", config.ground_truth.scan.max_incidence_deg);
  const ConfigNode g = root.section("ground_truth");
  g.read("sharp_angle_deg", config.ground_truth.sharp.angle_deg);
  g.read("crease_scale", config.ground_truth.crease_scale);
  g.read("crease_min_length", config.ground_truth.crease_min_length);
  g.read("spacing_k", config.ground_truth.spacing.k);
  std::string pair_rule = pair_rule_name(config.ground_truth.labels.pair_rule);
  g.read("pair_rule", pair_rule);
  config.ground_truth.labels.pair_rule = parse_pair_rule(pair_rule, g.where("pair_rule"));
  g.read("across_radius", config.ground_truth.labels.across_radius);
  g.read("patch_radius", config.ground_truth.labels.patch_radius);
  g.read("feature_band", config.ground_truth.labels.feature_band);
  g.read("sigma_f", config.ground_truth.labels.sigma_f);
  g.read("balance_threshold", config.ground_truth.labels.balance_threshold);
  const ConfigNode proc = root.section("procedural");
  proc.read("count", config.procedural.count);
  proc.read("smooth_count", config.procedural.smooth_count);
  proc.read("seed", config.procedural.seed);
  proc.read("levels_per_shape", config.procedural.levels_per_shape);
  root.finish();

  if (config.procedural.levels_per_shape > config.noise_levels.size())
    throw Error(proc.where("levels_per_shape") + " exceeds the number of noise_levels");
  if (config.noise_levels.empty()) throw Error(d.where("noise_levels") + " must list at least one level");
  for (double level : config.noise_levels)
    if (!(level >= 0 && level < 1)) throw Error(d.where("noise_levels") + " must hold fractions of the diagonal in [0, 1)");
  if (config.ground_truth.sampling.num_points < 16) throw Error(s.where("num_points") + " must be at least 16");
  const VirtualScanParams& scan = config.ground_truth.scan;
  if (scan.viewpoints < 0) throw Error(s.where("scan_viewpoints") + " must be 0 (area samples) or positive");
  if (!(scan.distance > 0.5)) throw Error(s.where("scan_distance") + " must exceed 0.5 (the viewpoints outside the box)");
  if (!(scan.max_incidence_deg > 0 && scan.max_incidence_deg < 90))
    throw Error(s.where("scan_max_incidence_deg") + " must lie in (0, 90)");
  if (config.ground_truth.threads < 0) throw Error(d.where("threads") + " must be 0 (all cores) or positive");
  if (!(config.ground_truth.crease_scale >= 0)) throw Error(g.where("crease_scale") + " must be 0 (off) or positive");
  if (!(config.ground_truth.crease_min_length >= 0)) throw Error(g.where("crease_min_length") + " must be 0 or positive");
  if (config.ground_truth.spacing.k < 1) throw Error(g.where("spacing_k") + " must be at least 1");
  const auto& l = config.ground_truth.labels;
  const std::pair<const char*, double> positive[] = {
      {"across_radius", l.across_radius}, {"patch_radius", l.patch_radius}, {"feature_band", l.feature_band}, {"sigma_f", l.sigma_f}};
  for (const auto& [key, value] : positive)
    if (!(value > 0)) throw Error(g.where(key) + " must be positive");
  if (!(config.ground_truth.sharp.angle_deg > 0 && config.ground_truth.sharp.angle_deg < 90))
    throw Error(g.where("sharp_angle_deg") + " must be in (0, 90)");
  return config;
}

namespace {
std::string numbered_name(const char* kind, uint64_t seed, size_t k) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%04zu", k);
  return kind + std::to_string(seed) + "-" + digits;
}
}  // namespace

std::string procedural_name(uint64_t seed, size_t k) { return numbered_name("cad", seed, k); }
std::string procedural_smooth_name(uint64_t seed, size_t k) { return numbered_name("smooth", seed, k); }

std::string default_meshes_dir() {
  if (const char* cache = std::getenv("DFNF_CACHE"); cache && *cache) return std::string(cache) + "/data/meshes";
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/dfnf/data/meshes";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/dfnf/data/meshes";
}

std::vector<std::string> read_split(const std::string& path) {
  std::istringstream in(read_text_file(path, "split list"));
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    const size_t e = line.find_last_not_of(" \t\r");
    names.push_back(line.substr(b, e - b + 1));
  }
  if (names.empty()) throw Error(path + ": split list names no meshes");
  return names;
}

}  // namespace dfnf
