#pragma once
/// \file
/// Distances between a result cloud and the ground truth (paper §8, Table 2).
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

/// Distance from each point to the mesh surface (CGAL AABB tree), N.
std::vector<double> distances_to_mesh(const Points& points, const TriangleMesh& mesh, int threads = 0);

/// The unit normal of the mesh triangle nearest to each point (CGAL AABB tree), N: the exact
/// surface's normal where the point projects onto it, the reference a perfect estimator of the
/// true surface would give (see analysis/msae_by_edge_distance, --exact-surface).
Normals nearest_face_normals(const Points& points, const TriangleMesh& mesh, int threads = 0);

/// √(mean d²) / D × 10³: the paper's RMSE with the bounding-box diagonal D scaled to 1.
double rmse_per_mille(const std::vector<double>& distances, double diagonal);

/// Chamfer distance with D = 1, × 10⁵: mean_i min_j ‖a_i − b_j‖² + mean_j min_i ‖b_j − a_i‖²,
/// both divided by D².
double chamfer_e5(const Points& a, const Points& b, double diagonal, int threads = 0);

}  // namespace dfnf
