#pragma once
/// \file
/// Keeps the sharp features of a mesh that are creases at the scale its sampling resolves.
///
/// The mesh-level test (ground_truth/sharp_set.h) looks at one pair of triangles at a time, so
/// on a coarse triangulation of a smooth surface it marks the facets' own turning as sharp. A
/// real crease is a curve along which the surface's two sides differ by more than the sharp
/// angle while each side on its own turns less. Each mesh-level sharp edge is tested again at
/// its midpoint g, over the clean samples within `radius` of g:
///   - each sample goes to the side of the edge whose face it lies towards (its offset from g,
///     perpendicular to the edge, against each face's in-plane direction away from the edge),
///     and within a side to the inner band (offset < radius/2) or the outer band;
///   - per side, the inner band's mean normal is the side's normal, and its angle to the outer
///     band's mean normal is how much that side turns on its own;
///   - the edge stays when the angle between the two sides' normals, less the larger of the
///     two turns, exceeds 2·angle_deg (the mesh-level edge test's angle between face normals).
/// Kept edges that share vertices form feature curves; a curve shorter than min_curve_length
/// in total is dropped. A sharp vertex stays when it ends a kept edge; other vertices of the
/// mesh-level set (such as the vertices of a coarse sphere) are dropped.
///
/// On a cube or a CAD part each side is flat near an edge, so the jump is the dihedral angle
/// and the turns are 0. On a smooth surface, coarsely triangulated or not, the normal turns at
/// about the same rate beside the edge as across it. Measured on Debian's CGAL demo meshes at
/// 20,000 samples and 1 % noise (docs/learning.md, docs/tuning/feature_shares.md): the feature share of armadillo drops from
/// 88 % to 1 %, while fandisk, joint, octahedron, cube-meshed, part and star keep theirs.
#include "core/triangle_mesh.h"
#include "ground_truth/sample_mesh.h"
#include "ground_truth/sharp_set.h"

namespace dfnf {

class KdTree;

struct CreaseTestParams {
  double radius = 0;            ///< the test's radius, in the mesh's units (> 0)
  double min_curve_length = 0;  ///< shortest feature curve kept, in the mesh's units (0: all)
  double angle_deg = 18.0;      ///< the sharp angle detect_sharp_features used
};

/// Inputs: the mesh, its sharp features (detect_sharp_features), its clean samples with their
/// face normals and a kd-tree over them. Returns the subset of `features` that passes the test
/// above, in the same order. Throws dfnf::Error for a non-positive radius or a negative length.
SharpFeatures keep_resolved_creases(const TriangleMesh& mesh, const SharpFeatures& features, const SurfaceSamples& clean,
                                    const KdTree& clean_tree, const CreaseTestParams& params);

}  // namespace dfnf
