#pragma once
/// \file
/// Outliers for the robustness study (the paper's stated limitation). A share of the points is
/// thrown off the surface: each chosen point moves by a vector drawn uniformly from a ball of
/// radius `radius` (the study uses 5 % of the diagonal, five times the 1 % noise σ). Points are
/// displaced rather than added, so that index i still comes from clean sample i and every
/// metric keeps its correspondence.
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace dfnf {

/// Moves round(fraction·N) distinct points, chosen by `seed`; returns the mask of moved points.
/// Throws dfnf::Error unless 0 ≤ fraction ≤ 1 and radius ≥ 0.
std::vector<uint8_t> add_outliers(Points& points, double fraction, double radius, uint64_t seed);

}  // namespace dfnf
