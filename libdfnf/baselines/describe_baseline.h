#pragma once
/// \file
/// A baseline's name with its configuration, for table headers: "PCA (k=100)",
/// "PCA (k=100) + Lu 2018 (k=20, 10 it., 1 round)". Radii are in r_avg, angles in degrees.
#include <string>

#include "baselines/normal_baselines.h"
#include "baselines/position_baselines.h"

namespace dfnf {

/// For the names of normal_baseline_names(). Throws dfnf::Error for any other name.
std::string describe_normal_baseline(const std::string& method, const NormalBaselineParams& params);

/// For the names of position_baseline_names(). Throws dfnf::Error for any other name.
std::string describe_position_baseline(const std::string& method, const PositionBaselineParams& params);

}  // namespace dfnf
