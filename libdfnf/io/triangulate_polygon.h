#pragma once
/// \file
/// Triangulates one polygon face of a mesh file by ear clipping in the polygon's plane, so that
/// a concave face (an L, a star) gives triangles that cover exactly the face. A fan from the
/// first vertex would put triangles outside a concave face, and samples drawn from them off it.
#include <array>
#include <vector>

#include "core/types.h"

namespace dfnf {

/// `polygon`: indices into `vertices`, in order around the face (at least 3, all valid).
/// Returns polygon.size() - 2 triangles with the polygon's winding. The plane is the one of
/// Newell's normal; the polygon is projected on it along its dominant axis. A degenerate
/// polygon (all vertices collinear, or self-intersecting so that no ear is left) is finished
/// as a fan. Triangles are returned as `std::array<int, 3>` of the original indices.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<long>& polygon, const Points& vertices);

}  // namespace dfnf
