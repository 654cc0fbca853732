#pragma once
/// \file
/// Distances between a result cloud and the ground truth (paper §8, Table 2).
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

/// Distance from each point to the mesh surface (CGAL AABB tree), N.
std::vector<double> distances_to_mesh(const Points& points, const TriangleMesh& mesh, int threads = 0);

/// √(mean d²) / D × 10³: the paper's RMSE with the bounding-box diagonal D scaled to 1.
double rmse_per_mille(const std::vector<double>& distances, double diagonal);

/// Chamfer distance with D = 1, × 10⁵: mean_i min_j ‖a_i − b_j‖² + mean_j min_i ‖b_j − a_i‖²,
/// both divided by D².
double chamfer_e5(const Points& a, const Points& b, double diagonal, int threads = 0);

}  // namespace dfnf
