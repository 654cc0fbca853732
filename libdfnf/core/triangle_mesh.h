#pragma once
/// \file
/// A triangle mesh as read from OFF/OBJ/PLY. Polygons are fan-triangulated on reading.
#include <array>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct TriangleMesh {
  Points vertices;                      ///< V×3
  std::vector<std::array<int, 3>> faces;  ///< F×3 vertex indices, counter-clockwise seen from outside
};

/// Diagonal length of the axis-aligned bounding box of `points` (0 for an empty set).
double bounding_box_diagonal(const Points& points);

}  // namespace dfnf
