#include "data/patch_augment.h"

#include <algorithm>
#include <random>
#include <vector>

namespace dfnf {

FrameAugmentation draw_frame_augmentation(uint64_t seed, bool swap, bool flip) {
  std::mt19937_64 rng(seed);
  const uint64_t bits = rng();
  FrameAugmentation a;
  a.swap = swap && (bits & 1);
  a.flip_x = flip && (bits & 2);
  a.flip_y = flip && (bits & 4);
  a.flip_z = flip && (bits & 8);
  return a;
}

void augment_map(const FrameAugmentation& a, float* map, int m) {
  if (a.swap)
    for (int r = 0; r < m; ++r)
      for (int c = r + 1; c < m; ++c) std::swap(map[r * m + c], map[c * m + r]);
  if (a.flip_x)
    for (int r = 0; r < m; ++r) std::reverse(map + r * m, map + (r + 1) * m);
  if (a.flip_y)
    for (int r = 0; r < m / 2; ++r) std::swap_ranges(map + r * m, map + (r + 1) * m, map + (m - 1 - r) * m);
  if (a.flip_z)
    for (int k = 0; k < m * m; ++k) map[k] = -map[k];
}

Vec3 augment_label(const FrameAugmentation& a, Vec3 v) {
  if (a.swap) std::swap(v.x(), v.y());
  if (a.flip_x) v.x() = -v.x();
  if (a.flip_y) v.y() = -v.y();
  if (a.flip_z) v.z() = -v.z();
  if (v.z() < 0) v = -v;
  return v;
}

}  // namespace dfnf
