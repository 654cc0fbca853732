#include "noise/outliers.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"

namespace dfnf {

std::vector<uint8_t> add_outliers(Points& points, double fraction, double radius, uint64_t seed) {
  if (!(fraction >= 0 && fraction <= 1)) throw Error("outliers: the fraction must lie in [0, 1]");
  if (!(radius >= 0) || !std::isfinite(radius)) throw Error("outliers: the radius must be finite and non-negative");
  std::mt19937_64 rng(seed);
  std::vector<size_t> order(points.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::shuffle(order.begin(), order.end(), rng);
  const size_t count = static_cast<size_t>(std::llround(fraction * static_cast<double>(points.size())));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<uint8_t> moved(points.size(), 0);
  for (size_t c = 0; c < count; ++c) {
    Vec3 offset;
    do offset = Vec3(unit(rng), unit(rng), unit(rng));
    while (offset.squaredNorm() > 1.0);
    points[order[c]] += radius * offset;
    moved[order[c]] = 1;
  }
  return moved;
}

}  // namespace dfnf
