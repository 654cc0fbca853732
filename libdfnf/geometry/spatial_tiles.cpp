#include "geometry/spatial_tiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.h"

namespace dfnf {

namespace {

// Splits rows[first, last) (a node of box [lower, upper]) into tiles appended to `tiles`.
// `parts` tiles of about equal counts, each at most max_points.
void split(const Points& points, std::vector<size_t>& rows, size_t first, size_t last, const Vec3& lower,
           const Vec3& upper, size_t parts, std::vector<Tile>& tiles) {
  const size_t count = last - first;
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for (size_t r = first; r < last; ++r) {
    low = low.cwiseMin(points[rows[r]]);
    high = high.cwiseMax(points[rows[r]]);
  }
  int axis = 0;
  (high - low).maxCoeff(&axis);
  if (parts <= 1 || !(high[axis] > low[axis])) {  // small enough, or all points coincide
    Tile tile{lower, upper, {rows.begin() + static_cast<std::ptrdiff_t>(first), rows.begin() + static_cast<std::ptrdiff_t>(last)}, {}};
    std::sort(tile.core.begin(), tile.core.end());
    tiles.push_back(std::move(tile));
    return;
  }
  // The quantile along the axis that leaves ⌊parts/2⌋ tiles' share below it (the median for an
  // even count of parts), ties broken by index, so that the split does not depend on the order
  // of the rows.
  const size_t left_parts = parts / 2;
  const size_t middle = first + static_cast<size_t>(static_cast<unsigned __int128>(count) * left_parts / parts);
  const auto before = [&](size_t a, size_t b) {
    return points[a][axis] < points[b][axis] || (points[a][axis] == points[b][axis] && a < b);
  };
  std::nth_element(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.begin() + static_cast<std::ptrdiff_t>(middle),
                   rows.begin() + static_cast<std::ptrdiff_t>(last), before);
  const double plane = points[rows[middle]][axis];
  Vec3 left_upper = upper, right_lower = lower;
  left_upper[axis] = plane;
  right_lower[axis] = plane;
  split(points, rows, first, middle, lower, left_upper, left_parts, tiles);
  split(points, rows, middle, last, right_lower, upper, parts - left_parts, tiles);
}

}  // namespace

double squared_distance_to_box(const Vec3& p, const Vec3& lower, const Vec3& upper) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double outside = std::max({0.0, lower[a] - p[a], p[a] - upper[a]});
    d2 += outside * outside;
  }
  return d2;
}

std::vector<Tile> make_tiles(const Points& points, const TileParams& params) {
  if (points.empty()) throw Error("tiles: the cloud is empty");
  if (params.max_points == 0) throw Error("tiles: max_points must be at least 1");
  if (!(params.halo >= 0)) throw Error("tiles: the halo must be 0 or positive");
  std::vector<size_t> rows(points.size());
  std::iota(rows.begin(), rows.end(), size_t{0});
  const Vec3 everywhere = Vec3::Constant(std::numeric_limits<double>::infinity());
  std::vector<Tile> tiles;
  const size_t parts = (points.size() + params.max_points - 1) / params.max_points;
  split(points, rows, 0, rows.size(), -everywhere, everywhere, parts, tiles);
  if (params.halo == 0) return tiles;  // no halo: the cores alone
  std::vector<size_t> owner(points.size());
  for (size_t t = 0; t < tiles.size(); ++t)
    for (const size_t i : tiles[t].core) owner[i] = t;
  const double h2 = params.halo * params.halo;
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t t = 0; t < tiles.size(); ++t)
      if (t != owner[i] && squared_distance_to_box(points[i], tiles[t].lower, tiles[t].upper) <= h2)
        tiles[t].halo.push_back(i);
  return tiles;
}

}  // namespace dfnf
