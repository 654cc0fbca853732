#pragma once
/// \file
/// The on-disk form of a labeled noisy cloud: one binary PLY whose vertex element holds the
/// noisy position, the surface-GT normal and the labels, so that MeshLab or CloudCompare can
/// colour it by `label` and the trainer can read it back.
///
/// Vertex properties, in order:
///   x y z (double)      noisy position
///   nx ny nz (double)   surface-GT normal (of the nearest clean sample)
///   label (float)       1 = feature point, 0 = non-feature point
///   balance (float)     1 = balance point (left out of feature-net training)
///   theta (float)       angle between n1 and n2, radians
///   weight (float)      g(θ), the classifier loss weight
///   w1 w2 (float)       priorities ω1 ≥ ω2
///   n1x n1y n1z n2x n2y n2z (float)  dominant and secondary normal
///   nearest (float)     index of the nearest clean sample (exact below 2^24 points)
/// Row i is made from clean sample i (its source) in the mesh's clean.ply.
#include <string>

#include "core/point_cloud.h"
#include "ground_truth/point_labels.h"

namespace dfnf {

PointCloud labeled_cloud_to_ply(const Points& noisy, const PointLabels& labels);

/// Reads the file written from labeled_cloud_to_ply(). Throws dfnf::Error naming the file and
/// the first missing property.
void read_labeled_cloud(const std::string& path, Points& noisy, PointLabels& labels);

}  // namespace dfnf
