#pragma once
/// \file
/// Angular error of estimated normals (paper §8, Table 1). Normals are unoriented: the angle
/// of a pair is acos|n·g| in [0, π/2].
#include <vector>

#include "core/types.h"

namespace dfnf {

struct NormalError {
  double msae = 0;           ///< mean squared angle, rad²
  double rms_angle_deg = 0;  ///< √msae in degrees
  double pgp5 = 0, pgp10 = 0;  ///< share of points with angle < 5° / < 10°
  size_t count = 0;
};

/// The unoriented angle acos|a·b|/(|a||b|) in radians; π/2 when either vector is zero.
double normal_angle(const Vec3& a, const Vec3& b);
/// Per-point angles in radians; throws dfnf::Error if the sizes differ.
std::vector<double> normal_angles(const Normals& estimated, const Normals& truth);
/// The summary of those angles (optionally over the points where `mask` is non-zero).
NormalError summarize_normal_error(const std::vector<double>& angles, const std::vector<uint8_t>* mask = nullptr);

}  // namespace dfnf
