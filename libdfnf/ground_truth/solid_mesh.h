#pragma once
/// \file
/// What the procedural shape generators share: a random source whose numbers the standard
/// fixes, seed mixing for redraws, the canonical form of a generated mesh and the check of a
/// closed solid.
#include <cstdint>
#include <functional>
#include <random>
#include <string>

#include "core/triangle_mesh.h"

namespace dfnf {

/// Uniform numbers from mt19937_64's raw output, which the standard fixes (the std
/// distributions differ between standard libraries), so a seed gives the same shape everywhere.
class PortableRandom {
 public:
  explicit PortableRandom(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  ///< in [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return uniform() < p; }
  Vec3 direction();  ///< uniform on the unit sphere

 private:
  std::mt19937_64 engine_;
};

/// splitmix64 of (seed, attempt): nearby pairs give unrelated streams.
uint64_t mix_seed(uint64_t seed, int attempt);

/// Vertices sorted lexicographically, each face rotated to start at its smallest index, faces
/// sorted: the bytes depend on the solid only, not on the order a mesher produced.
TriangleMesh sort_canonically(const TriangleMesh& mesh);

/// Centred on its bounding-box centre, scaled to a diagonal of 1, then sorted canonically.
TriangleMesh normalize_canonically(TriangleMesh mesh);

/// Volume enclosed by a closed mesh, positive when its faces are counter-clockwise from outside.
double signed_volume(const TriangleMesh& mesh);

/// What keeps `mesh` from being a closed, 2-manifold, connected, positively oriented solid
/// without self-intersections whose every triangle's smallest height is at least
/// `min_face_height` ("" when nothing does). Expects canonical vertex order
/// (sort_canonically), so that coincident vertices are neighbours.
std::string find_solid_defect(const TriangleMesh& mesh, double min_face_height);

/// Calls draw(draw_seed, attempt, &why) for attempt 0, 1, ... until it returns true; the first
/// draw gets `seed`, later ones mix_seed(seed, attempt), and a failed draw sets `why`.
/// \throws dfnf::Error naming `generator`, the seed and the last `why` when all `max_attempts`
///         draws fail, and telling to raise `params_name`::max_attempts.
void redraw_until_valid(const char* generator, const char* params_name, uint64_t seed, int max_attempts,
                        const std::function<bool(uint64_t draw_seed, int attempt, std::string* why)>& draw);

}  // namespace dfnf
