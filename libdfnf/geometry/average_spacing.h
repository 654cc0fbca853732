#pragma once
/// \file
/// r_avg, the cloud's average spacing, used to scale every radius in dfnf (patch radius
/// 5·r_avg, feature band 2·r_avg, σ_f = 2·r_avg, perturbation ε = ϖ·r_avg).
///
/// Definition (the same everywhere): the mean, over all points, of the mean Euclidean distance
/// from the point to its k nearest other points. k = 6 by default: the number of neighbours of
/// a point on a regular surface sampling, and the value CGAL's compute_average_spacing uses in
/// its examples.
#include "core/types.h"

namespace dfnf {

class KdTree;

struct AverageSpacingParams {
  int k = 6;        ///< neighbours per point, excluding the point itself
  int threads = 0;  ///< 0 = all cores
};

/// Inputs: `points` N×3 and a kd-tree over them. Returns r_avg > 0.
/// Throws dfnf::Error if N ≤ k (too few points to have k neighbours) or if all points coincide.
double compute_average_spacing(const Points& points, const KdTree& tree, const AverageSpacingParams& params = {});
/// The same, building its own kd-tree (for callers that need no tree afterwards).
double compute_average_spacing(const Points& points, const AverageSpacingParams& params = {});

}  // namespace dfnf
