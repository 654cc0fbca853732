#pragma once
/// \file
/// Shared value types. Positions and normals are double precision so that georeferenced
/// coordinates keep their precision; per-point scalars (labels, scores, errors) are float.
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace dfnf {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Points = std::vector<Vec3>;   ///< N×3
using Normals = std::vector<Vec3>;  ///< N×3, unit length (or empty)
using Index = std::int64_t;

}  // namespace dfnf
