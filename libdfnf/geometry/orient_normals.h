#pragma once
/// \file
/// Consistent orientation of unoriented normals, for downstream use (Poisson reconstruction):
/// dfnf's normals, like every learned peer's, are defined up to sign.
///   - "mst": CGAL mst_orient_normals (Hoppe 1992): a minimum spanning tree over the k-nearest
///     neighbour graph, seeded at the point with the largest z, which is turned to +z; a cloud
///     in several pieces (a graph of several components) gets one tree per piece, each seeded
///     at its own highest point; a cloud of k points or fewer joins every point to every other;
///   - "viewpoint:x,y,z": each normal turned toward the viewpoint (a scanner's position).
#include <string>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct OrientParams {
  std::string method = "none";  ///< "none", "mst" or "viewpoint:x,y,z"
  int k = 18;                   ///< neighbours of the MST graph
};

/// Flips normals in place; returns the number of points left unoriented (MST: those of pieces
/// of k points or fewer, or beyond the 64 largest-z-first pieces; they keep their sign). The index of every point is kept. Throws
/// dfnf::Error for an unknown method or a malformed viewpoint.
size_t orient_normals(const Points& points, Normals& normals, const OrientParams& params);

/// Throws the error orient_normals() would give for a malformed method, before any work.
void check_orient_method(const std::string& method);

}  // namespace dfnf
