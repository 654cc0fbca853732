#pragma once
/// \file
/// Spatial tiles of a point cloud, each with a halo: the points a tile's computation needs but
/// does not own. The cloud is to make T = ⌈N / max_points⌉ tiles of about N / T points each: its
/// box is split across its longest side at the quantile that leaves ⌊T/2⌋ tiles' share of the
/// points below the plane, and each side again for its own share of tiles, until a part is to
/// make one tile (a part whose points all coincide is not split). Every point is the *core* of exactly one tile. A tile's
/// *halo* is every other point within `halo` (> 0; none for 0) of the tile's box, so that any ball of radius
/// `halo` about a core point holds only core and halo points: a computation whose result at a
/// point depends on the points within `halo` of it gives, on core + halo, the result it gives on
/// the whole cloud.
///
/// The boxes partition space: a box's outer sides are infinite, its inner sides the split
/// planes, so a point moved across a plane still lies in some tile's box.
#include <cstddef>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct TileParams {
  size_t max_points = 1000000;  ///< core points per tile, at most (≥ 1)
  double halo = 0;              ///< the halo's width, in the points' units (≥ 0)
};

struct Tile {
  Vec3 lower, upper;          ///< the box: lower ≤ x ≤ upper per axis (−∞ and +∞ on the outside)
  std::vector<size_t> core;   ///< indices into the cloud, ascending
  std::vector<size_t> halo;   ///< indices of the other points within `halo` of the box, ascending
};

/// The tiles of `points`, in a fixed order (depth first, lower half first). Throws dfnf::Error
/// for an empty cloud, max_points = 0 or a negative or NaN halo.
std::vector<Tile> make_tiles(const Points& points, const TileParams& params);

/// The squared distance from p to the box [lower, upper] (0 inside).
double squared_distance_to_box(const Vec3& p, const Vec3& lower, const Vec3& upper);

}  // namespace dfnf
