#pragma once
/// \file
/// Smooth shapes with fine relief, for the real-scan benchmark: what a filter must keep and
/// not turn into facets or creases. Both are smooth everywhere (every dihedral angle is small
/// at their resolution), so no point of them is a feature point.
///   - make_bumpy_sphere: a sphere with Gaussian bumps (and dents) on it;
///   - make_engraved_plate: a gently domed plate with grooves of Gaussian section along lines
///     and circles, seen from above (an open sheet, its face normals up).
/// Both are scaled to a bounding-box diagonal of 1 and centred on the box centre; the same
/// params give the same mesh.
#include <cstdint>

#include "core/triangle_mesh.h"

namespace dfnf {

struct BumpySphereParams {
  int subdivisions = 6;        ///< icosahedron subdivisions, in [0, 8]: 20·4^s faces
  int bumps = 60;              ///< Gaussian bumps at random places on the sphere (≥ 0)
  double bump_height = 0.02;   ///< the largest bump's height, × the radius; half the bumps are dents
  double bump_width = 0.08;    ///< σ of a bump, in radians of the sphere (> 0)
  uint64_t seed = 1;
};

struct EngravedPlateParams {
  int cells = 300;             ///< grid cells along each side (≥ 2)
  double dome = 0.08;          ///< the centre's rise above the corners, × the side
  int grooves = 8;             ///< lines and circles, half each (≥ 0)
  double groove_depth = 0.005; ///< × the side
  double groove_width = 0.015; ///< σ of the groove's Gaussian section, × the side (> 0)
  uint64_t seed = 1;
};

/// Throws dfnf::Error for a parameter out of range (the message names it).
TriangleMesh make_bumpy_sphere(const BumpySphereParams& params = {});
/// Throws dfnf::Error for a parameter out of range (the message names it).
TriangleMesh make_engraved_plate(const EngravedPlateParams& params = {});

}  // namespace dfnf
