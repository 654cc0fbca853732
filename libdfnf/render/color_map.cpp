#include "render/color_map.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace dfnf {

Rgb heat_color(double t) {
  // Control points, evenly spaced in t.
  static const std::array<std::array<double, 3>, 6> stops{{{0.16, 0.19, 0.52},
                                                           {0.13, 0.45, 0.65},
                                                           {0.18, 0.68, 0.56},
                                                           {0.62, 0.82, 0.29},
                                                           {0.98, 0.75, 0.18},
                                                           {0.85, 0.17, 0.13}}};
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0) * (stops.size() - 1);
  const size_t i = std::min(static_cast<size_t>(t), stops.size() - 2);
  const double f = t - i;
  auto channel = [&](int c) { return static_cast<uint8_t>(std::lround(255 * ((1 - f) * stops[i][c] + f * stops[i + 1][c]))); };
  return {channel(0), channel(1), channel(2)};
}

void draw_color_bar(Canvas& canvas, int x, int y, int width, int height, const std::string& low, const std::string& high,
                    const std::string& title) {
  const Rgb ink{40, 40, 40};
  for (int row = 0; row < height; ++row) canvas.fill_rect(x, y + row, x + width, y + row + 1, heat_color(1.0 - row / double(height - 1)));
  canvas.line(x, y, x + width, y, ink);
  canvas.line(x, y + height, x + width, y + height, ink);
  canvas.line(x, y, x, y + height, ink);
  canvas.line(x + width, y, x + width, y + height, ink);
  canvas.text(x + width + 6, y, high, ink, 2);
  canvas.text(x + width + 6, y + height - 22, low, ink, 2);
  canvas.text(x, y - 30, title, ink, 2);
}

Canvas side_by_side(const std::vector<Canvas>& panels, const std::vector<std::string>& captions, int caption_scale) {
  if (panels.empty()) throw Error("side_by_side: no panels");
  if (captions.size() != panels.size()) throw Error("side_by_side: one caption per panel is needed");
  const int caption_height = 7 * caption_scale + 12;
  int width = 0, height = 0;
  for (const Canvas& p : panels) {
    width += p.width();
    height = std::max(height, p.height());
  }
  Canvas out(width, height + caption_height);
  int left = 0;
  for (size_t k = 0; k < panels.size(); ++k) {
    const Canvas& p = panels[k];
    for (int y = 0; y < p.height(); ++y)
      for (int x = 0; x < p.width(); ++x) out.set(left + x, caption_height + y, p.get(x, y));
    const int text_width = Canvas::text_width(captions[k], caption_scale);
    out.text(left + std::max(0, (p.width() - text_width) / 2), 6, captions[k], {30, 30, 30}, caption_scale);
    left += p.width();
  }
  return out;
}

}  // namespace dfnf
