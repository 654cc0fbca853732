#pragma once
/// \file
/// Patches flat enough that their PCA normal serves as well as a network's, so that inference
/// skips the networks there (InferenceParams::flat_thickness).
///
/// A patch is the set of points within `radius` of a point p (p included). Its thickness is
/// the RMS distance of those points to their own least-squares plane, √λ3 of their covariance
/// about their centroid (divided by their count), and its normal is that plane's, μ3. On a
/// plane with noise σ the thickness is about σ; an edge, a corner or a curve tighter than the
/// patch adds to it. A patch is flat where its thickness is at most a given multiple of the
/// cloud's median thickness: a scale that follows the noise there is, from pass to pass, with
/// no noise estimate.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/types.h"

namespace dfnf {

class KdTree;

/// Fills `thickness` and `normals` (μ3, unoriented) for `rows` of `cloud` (every point when
/// null); both are resized to the cloud and other rows keep their entries. A patch of fewer
/// than `min_points` points gets NaN and a zero normal. `tree` is built over `cloud`. Each
/// patch is read in index order (geometry/kd_tree.h), so a part of the cloud that holds a
/// row's whole patch gives the whole cloud's bits.
void patch_thickness(const Points& cloud, const KdTree& tree, double radius, int min_points,
                     const std::vector<size_t>* rows, int threads, std::vector<double>& thickness, Normals& normals);

/// The median of the thickness values that are not NaN, the k-th smallest for k = count / 2 (as
/// std::nth_element takes it); 0 for none.
double median_thickness(std::vector<double> thickness);

/// The thickness and μ3 of the points `neighbors` index into `cloud` (NaN and 0 for fewer than 3).
double plane_thickness(const Points& cloud, const std::vector<std::pair<size_t, double>>& neighbors, Vec3* normal);

}  // namespace dfnf
