#pragma once
/// \file
/// Random CAD-like solids for training: boolean unions and differences of a few primitives.
///
/// A shape starts from one base primitive and adds or subtracts more (up to max_primitives in
/// all), each rotated, scaled and centred near a random point of the current solid's surface,
/// so that it overlaps it; about a third of the differences drill a long thin cylinder. The
/// primitives are boxes, cylinders, cones and frustums, prisms over a random convex triangle or
/// quad, and wedges (prisms over a triangle with a drawn apex angle). Unions give concave
/// edges, differences give notches, holes and thin walls; the cylinder and cone rims are curved
/// sharp edges between smooth sides. The booleans are CGAL's corefinement
/// (Polygon_mesh_processing) in exact arithmetic; the result is rounded to doubles once, at the
/// end.
#include <cstdint>
#include <string>

#include "core/triangle_mesh.h"

namespace dfnf {

struct ProceduralCadParams {
  int min_primitives = 2;               ///< base included; ≥ 1
  int max_primitives = 5;               ///< ≥ min_primitives
  double difference_probability = 0.5;  ///< each added primitive is subtracted with this probability, else united
  int min_segments = 48;                ///< polygon of a cylinder or cone rim; ≥ 3
  int max_segments = 96;                ///< ≥ min_segments
  double min_wedge_angle_deg = 20.0;    ///< apex angle of a wedge's cross-section, in (0, 180)
  double max_wedge_angle_deg = 160.0;   ///< ≥ min_wedge_angle_deg, < 180
  double aligned_probability = 0.3;     ///< an added primitive keeps the base's axes (steps, slots),
                                        ///< else it gets a uniform random rotation
  double min_relative_size = 0.25;      ///< size of an added primitive relative to the base, > 0
  double max_relative_size = 0.8;       ///< ≥ min_relative_size
  double min_face_height = 1e-7;        ///< smallest triangle height accepted, relative to the diagonal; > 0
  int max_attempts = 10;                ///< whole-shape redraws before giving up; ≥ 1
};

/// A generated shape and how it was built.
struct ProceduralCad {
  TriangleMesh mesh;
  std::string description;  ///< e.g. "box 0.94x0.48x0.47 - hole r0.08 81seg + wedge 59deg h0.39"
  int attempt = 0;          ///< the redraw that succeeded, 0-based
};

/// A random CAD-like solid drawn from `seed`.
///
/// \param seed    the same seed (and params) gives the same mesh, byte for byte, on the same
///                platform and compiler; different seeds give different shapes.
/// \param params  see ProceduralCadParams; every field has a default.
/// \return a closed, 2-manifold, connected triangle mesh, counter-clockwise seen from outside
///         (positive volume), without self-intersections, centred on its bounding-box centre and
///         scaled to a bounding-box diagonal of 1. Every triangle's smallest height is at least
///         `min_face_height`, so no face is degenerate and every face normal is well defined.
///         Vertices are sorted lexicographically, faces start at their smallest index and are
///         sorted. From a few dozen faces (boxes and prisms) to about 3K (several cylinders).
///
/// Thread-safe: calls may run in parallel and give the same meshes as serial ones.
///
/// An added primitive is drawn again (up to 4 times each) when its boolean fails, splits the
/// solid, removes more than 80 % of it, or changes its volume by under 0.5 %. The whole shape
/// is redrawn, from a seed derived from (`seed`, attempt), when fewer than min_primitives could
/// be placed or the rounded mesh breaks a guarantee above (about 1 seed in 20 with defaults).
///
/// \throws dfnf::Error for a parameter out of range (the message names it), or when
///         `max_attempts` draws all fail (raise max_attempts, or widen the size ranges).
ProceduralCad make_procedural_cad(uint64_t seed, const ProceduralCadParams& params = {});

/// The mesh of make_procedural_cad(seed, params).
TriangleMesh make_procedural_cad_mesh(uint64_t seed, const ProceduralCadParams& params = {});

}  // namespace dfnf
