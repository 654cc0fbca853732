#pragma once
/// \file
/// Face normals and Thürmer (angle-weighted) vertex normals of a triangle mesh.
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

/// F×3 unit normals (right-hand rule on the vertex order); a degenerate face gets (0,0,0).
Normals compute_face_normals(const TriangleMesh& mesh);

/// V×3 unit vertex normals after Thürmer & Wüthrich 1998: the incident face normals weighted
/// by the face's interior angle at the vertex. OpenMesh's update_normals() is not
/// angle-weighted, hence our own. An isolated vertex gets (0,0,0).
/// `face_normals` must come from compute_face_normals(mesh).
Normals compute_thuermer_normals(const TriangleMesh& mesh, const Normals& face_normals);

/// Face areas, F.
std::vector<double> compute_face_areas(const TriangleMesh& mesh);

}  // namespace dfnf
