#pragma once
/// \file
/// The ground-truth sharp set Ψ of a mesh (paper §4, "Training labels"; docs/method.md).
///
/// A vertex is sharp when the angle between its Thürmer normal and one of its incident face
/// normals exceeds the threshold (18°). An edge is sharp by the same test applied to a point
/// inside it, whose Thürmer normal is the normalized mean of its incident face normals: for a
/// manifold edge, a dihedral angle between the face normals above 2 × 18°. Boundary edges (one
/// face) are never sharp: an open shell's rim is not a crease. Ψ is the sharp vertices plus
/// points along every sharp edge (its end points included) at spacing ≤ the given spacing, so
/// that Ψ covers whole edges and not only their end vertices. Corners come out of the vertex test.
#include <array>
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

struct SharpSetParams {
  double angle_deg = 18.0;
};

struct SharpFeatures {
  std::vector<int> vertices;              ///< sharp vertex indices, ascending
  std::vector<std::array<int, 2>> edges;  ///< sharp edges (a < b), sorted
};

SharpFeatures detect_sharp_features(const TriangleMesh& mesh, const SharpSetParams& params = {});

/// Ψ as points: sharp vertices, then the sharp edges sampled at spacing ≤ `spacing` (> 0).
/// Throws dfnf::Error for a non-positive spacing.
Points sample_sharp_set(const TriangleMesh& mesh, const SharpFeatures& features, double spacing);

}  // namespace dfnf
