#pragma once
/// \file
/// A two-face fit about a point near a sharp edge, from a pair of normals (n1, n2). It is the
/// membership ceiling of analysis/validation_breakdown: what the nearer face gives when each
/// plane is fitted to the neighbours truly on it. The fit is 2-means on planes: the patch
/// neighbours are split first by their own current normals (nearer n1 or n2), then the rounds
/// alternate between refitting each plane by weighted PCA (weight exp(−‖q − p‖²/h²)) and
/// reassigning each neighbour to the plane with the smaller residual. The point takes the
/// normal of the face nearer to it, with faces as half-planes bounded by the planes'
/// intersection line: the face whose clean samples are nearest, the surface-GT rule that the
/// labels and the position update use.
#include <vector>

#include "core/types.h"
#include "geometry/kd_tree.h"  // Neighbor

namespace dfnf {

struct TwoPlaneParams {
  double radius = 5.0;        ///< R, × r_avg (the height map's patch)
  int iterations = 4;         ///< assign/refit rounds
  double weight_radius = 2.5;  ///< h, × r_avg: neighbour weight exp(−d²/h²); 0 = uniform
  double min_angle_deg = 10;  ///< pairs closer than this are one plane: keep n1
  int min_support = 6;        ///< a plane needs this many neighbours to be refitted
};

struct TwoPlaneResult {
  Vec3 normal;      ///< the normal of the plane nearer to p
  Vec3 n1, n2;      ///< the refitted pair (n1 is the plane nearer to p)
  bool refined = false;  ///< false: the pair was degenerate, `normal` is the input n1
};

/// Refines the pair (n1, n2) of the point p.
///   - points, normals: the cloud, N×3, and its current unit normals, used for the first split;
///   - neighbors: indices into `points`, p's patch (within params.radius × r_avg);
///   - n1, n2: unit, unoriented; r_avg > 0.
/// Returns refined = false, with `normal` = n1, when n2 is zero or the pair starts or ends
/// closer than min_angle_deg; a plane left with fewer than min_support neighbours stops the
/// rounds and keeps its last fit. Throws nothing.
TwoPlaneResult fit_two_planes(const Points& points, const Normals& normals, const std::vector<Neighbor>& neighbors,
                              const Vec3& p, const Vec3& n1, const Vec3& n2, double r_avg, const TwoPlaneParams& params = {});

}  // namespace dfnf
