#pragma once
/// \file
/// Random smooth solids with thin parts, for training: what a feature detector must leave
/// alone. A shape is an ellipsoidal body with limbs (chains of tapered round cones, some ending
/// in a knob) and flat fins (thin ellipsoids, like ears) growing out of it, all joined by a
/// smooth minimum of their signed distances, so that the surface has no crease anywhere. Limbs
/// and fins are about as thick as a training patch is wide: a patch wraps round them as it
/// wraps round a crease, but no point of them is a feature point. The surface is meshed by
/// CGAL's Mesh_3 from the implicit function, finely enough that no two adjacent faces turn by
/// more than `max_dihedral_deg`.
#include <cstdint>
#include <string>

#include "core/triangle_mesh.h"

namespace dfnf {

struct ProceduralSmoothParams {
  int min_limbs = 2;                 ///< ≥ 0
  int max_limbs = 7;                 ///< ≥ min_limbs
  int max_fins = 2;                  ///< flat ellipsoids on the body, 0 to max_fins; ≥ 0
  double min_thickness = 0.015;      ///< radius of a limb (half-thickness of a fin), × the
                                     ///< finished diagonal of about 1; > 0
  double max_thickness = 0.06;       ///< ≥ min_thickness
  double facet_size = 0.012;         ///< Mesh_3's largest facet circumradius, × the diagonal; > 0
  double facet_distance = 0.00015;   ///< Mesh_3's largest facet-to-surface distance, × the diagonal; > 0
  double max_dihedral_deg = 30.0;    ///< the largest turn between adjacent faces accepted, in (0, 90)
  double min_face_height = 1e-7;     ///< smallest triangle height accepted, × the diagonal; > 0
  int max_attempts = 10;             ///< whole-shape redraws before giving up; ≥ 1
};

/// A generated shape and how it was built.
struct ProceduralSmooth {
  TriangleMesh mesh;
  std::string description;   ///< e.g. "body 1.00x0.62x0.41 + limb r0.031 2seg knob + fin t0.022"
  double max_dihedral_deg = 0;  ///< the largest turn between adjacent faces of `mesh`
  int attempt = 0;           ///< the redraw that succeeded, 0-based
};

/// A random smooth solid drawn from `seed`.
///
/// \param seed    the same seed (and params) gives the same mesh, byte for byte, on the same
///                platform and compiler; different seeds give different shapes.
/// \param params  see ProceduralSmoothParams; every field has a default.
/// \return a closed, 2-manifold, connected triangle mesh, counter-clockwise seen from outside,
///         without self-intersections, centred on its bounding-box centre and scaled to a
///         bounding-box diagonal of 1, whose adjacent faces turn by at most `max_dihedral_deg`.
///         Vertices are sorted lexicographically, faces start at their smallest index and are
///         sorted. Some 10K to 60K faces with the defaults.
///
/// Thread-safe: calls may run in parallel and give the same meshes as serial ones.
///
/// A draw whose mesh breaks a guarantee above is redrawn from a seed derived from (`seed`,
/// attempt).
/// \throws dfnf::Error for a parameter out of range (the message names it), or when
///         `max_attempts` draws all fail.
ProceduralSmooth make_procedural_smooth(uint64_t seed, const ProceduralSmoothParams& params = {});

/// The mesh of make_procedural_smooth(seed, params).
TriangleMesh make_procedural_smooth_mesh(uint64_t seed, const ProceduralSmoothParams& params = {});

/// The largest turn between the normals of two faces that share an edge, in degrees (0 for a
/// mesh without shared edges). Expects a consistently oriented mesh.
double max_dihedral_turn_deg(const TriangleMesh& mesh);

}  // namespace dfnf
