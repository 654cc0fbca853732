#pragma once
/// \file
/// r_avg, the cloud's average spacing, used to scale every radius in dfnf (patch radius
/// 5·r_avg, feature band 2·r_avg, σ_f = 2·r_avg, perturbation ε = ϖ·r_avg).
///
/// Definition (the same everywhere): each point's spacing d_i is the mean Euclidean distance
/// from it to its k nearest other points; r_avg is the mean of the d_i that lie within a factor
/// `band` of their median. k = 6 by default: the number of neighbours of a point on a regular
/// surface sampling, and the value CGAL's compute_average_spacing uses in its examples.
///
/// The band keeps a minority of points far denser or sparser than the rest (a small dense
/// object beside the scan, scattered outliers) from setting the scale of every radius: 100
/// near-coincident points far from a 5,000-point cloud lowered a plain mean by 2 % and turned
/// the main object's normals by a median 2.6° (90th percentile 12°). On the training clouds
/// at 0.5–2 % noise no point or at most one lies outside a band of 4, so there r_avg is the
/// plain mean.
#include <cstdint>
#include <vector>

#include "core/types.h"

namespace dfnf {

class KdTree;

struct AverageSpacingParams {
  int k = 6;        ///< neighbours per point, excluding the point itself
  int threads = 0;  ///< 0 = all cores
  double band = 4;  ///< d_i counts when within [median / band, median × band] (≥ 1)
};

/// Inputs: `points` N×3 and a kd-tree over them. Returns r_avg > 0. When `typical` is given it
/// is resized to N and flags the points whose d_i counted (within the band): the noise scales
/// (estimate_plane_noise, estimate_surface_noise) take their medians over these points alone, so
/// that the same minority sets none of dfnf's scales.
/// Throws dfnf::Error if N ≤ k (too few points to have k neighbours), if all points coincide,
/// or if k < 1 or band < 1.
double compute_average_spacing(const Points& points, const KdTree& tree, const AverageSpacingParams& params = {},
                               std::vector<uint8_t>* typical = nullptr);
/// The same, building its own kd-tree (for callers that need no tree afterwards).
double compute_average_spacing(const Points& points, const AverageSpacingParams& params = {});

/// The pieces of compute_average_spacing, for a run that holds the cloud in parts (tiles):
/// d_i of the points `rows` (every point when null), in that order, over the points `tree`
/// indexes. `reaches`, when given, receives per row the distance its answer looked at (its k-th
/// neighbour's; ∞ where the points hold fewer than k others): a part that holds every point
/// within a row's reach of it gives that row the d_i of the whole cloud.
std::vector<double> point_spacings(const Points& points, const KdTree& tree, int k, const std::vector<size_t>* rows,
                                   int threads = 0, std::vector<double>* reaches = nullptr);

/// The d_i that count: within [median / band, median × band]; every one when the median is 0
/// (over half the points coincide with k others).
struct SpacingBand {
  double low = 0, high = 0;
  bool holds(double d) const { return d >= low && d <= high; }
};
SpacingBand spacing_band(double median, double band);

}  // namespace dfnf
