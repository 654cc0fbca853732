#pragma once
/// \file
/// The classical baselines' parameters as one config, read from YAML (configs/baselines.yaml).
/// Its two sections mirror the structs, one subsection per method named as dfnf-compare names
/// it:
///
///     normals:                 # NormalBaselineParams (baselines/normal_baselines.h)
///       pca: {k: 100}
///       jet: {k: 100, degree: 2}
///       vcm: {offset_radius: 5, convolution_radius: 3}
///       bf: {radius: 5, sigma_deg: 20, iterations: 5, initial: {k: 100}}
///     filters:                 # PositionBaselineParams (baselines/position_baselines.h)
///       jet-smooth: {k: 100, degree: 2}
///       bilateral: {k: 60, sharpness_deg: 25, iterations: 3, initial: {k: 100}}
///       wlop: {radius: 4, iterations: 35}
///       pca+update: {rounds: 6, normals: {k: 100}, update: {k: 20, iterations: 10, normal_sigma: 0.35,
///                                                           sheet_scale: 2, min_sheet: 0.1}}
///       bf+update: {rounds: 6, normals: {...as normals.bf}, update: {...as pca+update}}
///       pca+lu2018: {rounds: 1, normals: {k: 100}, update: {k: 20, iterations: 10}}
///
/// A missing key keeps the struct's default; an unknown key, a value of the wrong type or out
/// of range is a dfnf::Error naming the file, the key and its line. "pca+lu2018" is the paper's
/// unweighted update, so its `update` has no normal or sheet weights to set.
#include <string>

#include "baselines/normal_baselines.h"
#include "baselines/position_baselines.h"

namespace dfnf {

struct BaselineConfig {
  NormalBaselineParams normals;
  PositionBaselineParams filters;
};

/// Reads `path`. Throws dfnf::Error on a missing file, a syntax error or a bad key or value.
BaselineConfig load_baseline_config(const std::string& path);
/// The same from YAML text; `origin` names it in messages.
BaselineConfig parse_baseline_config(const std::string& text, const std::string& origin);

/// The resolved config as YAML that parse_baseline_config() reads back to the same values.
std::string format_baseline_config(const BaselineConfig& config);

}  // namespace dfnf
