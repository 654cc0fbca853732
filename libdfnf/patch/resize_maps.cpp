#include "patch/resize_maps.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace dfnf {

namespace {
struct Tap {
  int lo, hi;
  float t;
};

std::vector<Tap> make_taps(int in_size, int out_size) {
  std::vector<Tap> taps(out_size);
  const double scale = static_cast<double>(in_size) / out_size;
  for (int j = 0; j < out_size; ++j) {
    const double x = std::clamp((j + 0.5) * scale - 0.5, 0.0, static_cast<double>(in_size - 1));
    const int lo = static_cast<int>(std::floor(x));
    taps[j] = {lo, std::min(lo + 1, in_size - 1), static_cast<float>(x - lo)};
  }
  return taps;
}
}  // namespace

void resize_maps(const float* in, size_t count, int in_size, int out_size, float* out) {
  if (in_size < 1 || out_size < 1) throw Error("resize_maps: sizes must be positive");
  const std::vector<Tap> taps = make_taps(in_size, out_size);
  const size_t in_cells = static_cast<size_t>(in_size) * in_size, out_cells = static_cast<size_t>(out_size) * out_size;
  for (size_t b = 0; b < count; ++b) {
    const float* src = in + b * in_cells;
    float* dst = out + b * out_cells;
    for (int r = 0; r < out_size; ++r) {
      const Tap& ty = taps[r];
      const float* row0 = src + ty.lo * in_size;
      const float* row1 = src + ty.hi * in_size;
      for (int c = 0; c < out_size; ++c) {
        const Tap& tx = taps[c];
        const float top = row0[tx.lo] + tx.t * (row0[tx.hi] - row0[tx.lo]);
        const float bottom = row1[tx.lo] + tx.t * (row1[tx.hi] - row1[tx.lo]);
        dst[r * out_size + c] = top + ty.t * (bottom - top);
      }
    }
  }
}

std::vector<float> resize_maps(const std::vector<float>& in, int in_size, int out_size) {
  const size_t in_cells = static_cast<size_t>(in_size) * in_size;
  if (in_cells == 0 || in.size() % in_cells) throw Error("resize_maps: buffer is not a whole number of maps");
  const size_t count = in.size() / in_cells;
  std::vector<float> out(count * out_size * out_size);
  resize_maps(in.data(), count, in_size, out_size, out.data());
  return out;
}

}  // namespace dfnf
