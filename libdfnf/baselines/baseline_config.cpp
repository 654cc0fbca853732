#include "baselines/baseline_config.h"

#include <fmt/format.h>

#include "core/config_node.h"
#include "core/error.h"

namespace dfnf {

namespace {

void at_least(const ConfigNode& node, const char* key, double value, double least) {
  if (!(value >= least)) throw Error(fmt::format("{} must be at least {:g}, not {:g}", node.where(key), least, value));
}
void positive(const ConfigNode& node, const char* key, double value) {
  if (!(value > 0)) throw Error(fmt::format("{} must be positive, not {:g}", node.where(key), value));
}

void read_pca(const ConfigNode& node, PcaNormalParams& p) {
  node.read("k", p.k);
  at_least(node, "k", p.k, 3);
}

void read_bf(const ConfigNode& node, BilateralNormalParams& p) {
  node.read("radius", p.radius);
  node.read("sigma_deg", p.sigma_deg);
  node.read("iterations", p.iterations);
  read_pca(node.section("initial"), p.initial);
  positive(node, "radius", p.radius);
  positive(node, "sigma_deg", p.sigma_deg);
  at_least(node, "iterations", p.iterations, 0);
}

void read_update(const ConfigNode& node, PositionUpdateParams& p) {
  node.read("k", p.k);
  node.read("iterations", p.iterations);
  node.read("normal_sigma", p.normal_sigma);
  node.read("sheet_scale", p.sheet_scale);
  node.read("min_sheet", p.min_sheet);
  at_least(node, "k", p.k, 1);
  at_least(node, "iterations", p.iterations, 1);
  at_least(node, "normal_sigma", p.normal_sigma, 0);
  at_least(node, "sheet_scale", p.sheet_scale, 0);
  at_least(node, "min_sheet", p.min_sheet, 0);
}

void read_rounds(const ConfigNode& node, int& rounds) {
  node.read("rounds", rounds);
  at_least(node, "rounds", rounds, 1);
}

void read_normals(const ConfigNode& node, NormalBaselineParams& p) {
  read_pca(node.section("pca"), p.pca);
  const ConfigNode jet = node.section("jet");
  jet.read("k", p.jet.k);
  jet.read("degree", p.jet.degree);
  at_least(jet, "k", p.jet.k, 6);  // a degree-2 jet has 6 coefficients
  at_least(jet, "degree", p.jet.degree, 1);
  const ConfigNode vcm = node.section("vcm");
  vcm.read("offset_radius", p.vcm.offset_radius);
  vcm.read("convolution_radius", p.vcm.convolution_radius);
  positive(vcm, "offset_radius", p.vcm.offset_radius);
  at_least(vcm, "convolution_radius", p.vcm.convolution_radius, 0);
  read_bf(node.section("bf"), p.bilateral);
}

void read_filters(const ConfigNode& node, PositionBaselineParams& p) {
  const ConfigNode jet = node.section("jet-smooth");
  jet.read("k", p.jet.k);
  jet.read("degree", p.jet.degree);
  at_least(jet, "k", p.jet.k, 6);
  at_least(jet, "degree", p.jet.degree, 1);

  const ConfigNode bilateral = node.section("bilateral");
  bilateral.read("k", p.bilateral.k);
  bilateral.read("sharpness_deg", p.bilateral.sharpness_deg);
  bilateral.read("iterations", p.bilateral.iterations);
  read_pca(bilateral.section("initial"), p.bilateral.initial);
  at_least(bilateral, "k", p.bilateral.k, 3);
  positive(bilateral, "sharpness_deg", p.bilateral.sharpness_deg);
  at_least(bilateral, "iterations", p.bilateral.iterations, 1);

  const ConfigNode wlop = node.section("wlop");
  wlop.read("radius", p.wlop.radius);
  wlop.read("iterations", p.wlop.iterations);
  positive(wlop, "radius", p.wlop.radius);
  at_least(wlop, "iterations", p.wlop.iterations, 1);

  const ConfigNode pca_update = node.section("pca+update");
  read_rounds(pca_update, p.pca_update.rounds);
  read_pca(pca_update.section("normals"), p.pca_update.normals);
  read_update(pca_update.section("update"), p.pca_update.update);

  const ConfigNode bf_update = node.section("bf+update");
  read_rounds(bf_update, p.bf_update.rounds);
  read_bf(bf_update.section("normals"), p.bf_update.normals);
  read_update(bf_update.section("update"), p.bf_update.update);

  const ConfigNode lu2018 = node.section("pca+lu2018");
  read_rounds(lu2018, p.lu2018.rounds);
  read_pca(lu2018.section("normals"), p.lu2018.normals);
  const ConfigNode plain = lu2018.section("update");
  plain.read("k", p.lu2018.update.k);
  plain.read("iterations", p.lu2018.update.iterations);
  at_least(plain, "k", p.lu2018.update.k, 1);
  at_least(plain, "iterations", p.lu2018.update.iterations, 1);
}

std::string pca_yaml(const PcaNormalParams& p) { return fmt::format("{{k: {}}}", p.k); }
std::string bf_yaml(const BilateralNormalParams& p) {
  return fmt::format("{{radius: {}, sigma_deg: {}, iterations: {}, initial: {}}}", p.radius, p.sigma_deg, p.iterations,
                     pca_yaml(p.initial));
}
std::string update_yaml(const PositionUpdateParams& p) {
  return fmt::format("{{k: {}, iterations: {}, normal_sigma: {}, sheet_scale: {}, min_sheet: {}}}", p.k, p.iterations,
                     p.normal_sigma, p.sheet_scale, p.min_sheet);
}

BaselineConfig read_config(const ConfigNode& root) {
  BaselineConfig c;
  read_normals(root.section("normals"), c.normals);
  read_filters(root.section("filters"), c.filters);
  root.finish();
  return c;
}

}  // namespace

BaselineConfig parse_baseline_config(const std::string& text, const std::string& origin) {
  return read_config(ConfigNode::parse(text, origin));
}

BaselineConfig load_baseline_config(const std::string& path) { return read_config(ConfigNode::load(path)); }

std::string format_baseline_config(const BaselineConfig& c) {
  const NormalBaselineParams& n = c.normals;
  const PositionBaselineParams& f = c.filters;
  std::string out = "normals:\n";
  out += fmt::format("  pca: {}\n", pca_yaml(n.pca));
  out += fmt::format("  jet: {{k: {}, degree: {}}}\n", n.jet.k, n.jet.degree);
  out += fmt::format("  vcm: {{offset_radius: {}, convolution_radius: {}}}\n", n.vcm.offset_radius, n.vcm.convolution_radius);
  out += fmt::format("  bf: {}\n", bf_yaml(n.bilateral));
  out += "filters:\n";
  out += fmt::format("  jet-smooth: {{k: {}, degree: {}}}\n", f.jet.k, f.jet.degree);
  out += fmt::format("  bilateral: {{k: {}, sharpness_deg: {}, iterations: {}, initial: {}}}\n", f.bilateral.k,
                     f.bilateral.sharpness_deg, f.bilateral.iterations, pca_yaml(f.bilateral.initial));
  out += fmt::format("  wlop: {{radius: {}, iterations: {}}}\n", f.wlop.radius, f.wlop.iterations);
  out += fmt::format("  pca+update: {{rounds: {}, normals: {}, update: {}}}\n", f.pca_update.rounds,
                     pca_yaml(f.pca_update.normals), update_yaml(f.pca_update.update));
  out += fmt::format("  bf+update: {{rounds: {}, normals: {}, update: {}}}\n", f.bf_update.rounds, bf_yaml(f.bf_update.normals),
                     update_yaml(f.bf_update.update));
  out += fmt::format("  pca+lu2018: {{rounds: {}, normals: {}, update: {{k: {}, iterations: {}}}}}\n", f.lu2018.rounds,
                     pca_yaml(f.lu2018.normals), f.lu2018.update.k, f.lu2018.update.iterations);
  return out;
}

}  // namespace dfnf
