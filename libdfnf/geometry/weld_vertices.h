#pragma once
/// \file
/// Merging coincident vertices. Some meshes are polygon soups, each face with its own copy of
/// its corners (boeing.off in libcgal-demo: 2741 vertices at 1264 positions). Without welding,
/// no edge is shared by two faces and no vertex sees its neighbours' faces, so the sharp set
/// would be empty.
#include <cstddef>

#include "core/triangle_mesh.h"

namespace dfnf {

/// Merges vertices with bit-identical coordinates (the first occurrence is kept, so welding a
/// mesh without duplicates changes nothing), then drops faces that collapsed to a segment or
/// a point. Returns the number of vertices removed.
size_t weld_coincident_vertices(TriangleMesh& mesh);

}  // namespace dfnf
