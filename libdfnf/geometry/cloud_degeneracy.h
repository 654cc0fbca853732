#pragma once
/// \file
/// Whether a whole cloud spans a volume, or lies on a plane, a line or one point: the input
/// shapes for which normals are undefined (a line) or trivially one plane's, which a user
/// should be told about at load rather than find out from the output.
#include <string>

#include "core/types.h"

namespace dfnf {

enum class Degeneracy {
  None,       ///< the points span three dimensions
  Coplanar,   ///< all points lie on one plane (within `relative_tolerance`)
  Collinear,  ///< all points lie on one line: a normal is any direction perpendicular to it
  Coincident  ///< all points are one point (or fewer than 2 points)
};

/// Classifies `points` (N×3) by the eigenvalues λ0 ≤ λ1 ≤ λ2 of their covariance: a spread
/// √λ below `relative_tolerance` × √λ2 counts as flat (λ2 itself is compared with the squared
/// bounding-box size). No throw.
Degeneracy detect_degeneracy(const Points& points, double relative_tolerance = 1e-6);

/// The unit normal of the least-squares plane of `points` (the covariance's thinnest direction);
/// +z for fewer than 2 distinct points. For a coplanar cloud it is the plane's normal to
/// rounding. No throw.
Vec3 plane_normal(const Points& points);

/// A one-line warning for a degenerate cloud ("PATH: all N points lie on one line ..."), or ""
/// for Degeneracy::None.
std::string degeneracy_warning(Degeneracy degeneracy, const std::string& path, size_t points);

}  // namespace dfnf
