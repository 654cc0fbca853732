#include "train/loss_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/canvas.h"

namespace dfnf {

void write_loss_plot(const std::string& path, const std::vector<EpochMetrics>& history, const std::string& title) {
  constexpr int W = 720, H = 420, left = 70, right = 20, top = 40, bottom = 50;
  const Rgb ink{40, 40, 40}, grid{225, 225, 225}, train{31, 119, 180}, val{255, 127, 14};
  Canvas canvas(W, H);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& m : history)
    for (double v : {m.train_loss, m.val_loss})
      if (v > 0 && std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (!(lo < INFINITY)) lo = 0.01, hi = 1;
  if (hi <= lo) hi = lo * 1.1;
  // A log axis padded around the data, so that a narrow range still fills the plot.
  const double pad = 0.08 * std::max(std::log10(hi) - std::log10(lo), 0.05);
  const double log_lo = std::log10(lo) - pad, log_hi = std::log10(hi) + pad;
  const int epochs = std::max(1, history.empty() ? 1 : history.back().epoch);
  auto px = [&](double epoch) { return left + (W - left - right) * (epochs == 1 ? 0.5 : (epoch - 1) / (epochs - 1)); };
  auto py = [&](double v) { return top + (H - top - bottom) * (log_hi - std::log10(v)) / (log_hi - log_lo); };
  // Grid lines at 1-2-5 steps of the decade when they are enough, else at a finer nice step.
  std::vector<double> levels;
  for (double d = std::floor(log_lo); d <= std::ceil(log_hi); ++d)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) >= log_lo && std::log10(v) <= log_hi) levels.push_back(v);
    }
  if (levels.size() < 4) {
    levels.clear();
    const double a = std::pow(10.0, log_lo), b = std::pow(10.0, log_hi);
    const double raw = (b - a) / 5, unit = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / unit < 2 ? unit : raw / unit < 5 ? 2 * unit : 5 * unit;
    for (double v = std::ceil(a / step) * step; v <= b; v += step)
      if (v > 0) levels.push_back(v);
  }
  for (double v : levels) {
    const int y = static_cast<int>(std::lround(py(v)));
    const std::string label = fmt::format("{:.3g}", v);
    canvas.line(left, y, W - right, y, grid);
    canvas.text(left - 8 - Canvas::text_width(label), y - 3, label, ink);
  }
  const int ticks = std::min(epochs, 10);
  for (int t = 0; t <= ticks; ++t) {
    const int epoch = 1 + static_cast<int>(std::lround(static_cast<double>(t) * (epochs - 1) / std::max(1, ticks)));
    const int x = static_cast<int>(std::lround(px(epoch)));
    canvas.line(x, H - bottom, x, H - bottom + 4, ink);
    const std::string label = std::to_string(epoch);
    canvas.text(x - Canvas::text_width(label) / 2, H - bottom + 9, label, ink);
  }
  canvas.line(left, top, left, H - bottom, ink);
  canvas.line(left, H - bottom, W - right, H - bottom, ink);
  canvas.text((W - Canvas::text_width("epoch")) / 2, H - 20, "epoch", ink);
  canvas.text(8, top - 24, "loss (log)", ink);
  // The title at double size where it fits, else at single size so that none of it is cut off.
  const int title_scale = Canvas::text_width(title, 2) <= W - left - 10 - right ? 2 : 1;
  canvas.text(left + 10, title_scale == 2 ? 12 : 16, title, ink, title_scale);
  auto curve = [&](double EpochMetrics::*field, Rgb color) {
    for (size_t i = 0; i < history.size(); ++i) {
      const double v = history[i].*field;
      if (!(v > 0)) continue;
      if (i > 0 && history[i - 1].*field > 0)
        canvas.line(px(history[i - 1].epoch), py(history[i - 1].*field), px(history[i].epoch), py(v), color, 2);
      canvas.disc(px(history[i].epoch), py(v), 3, color);
    }
  };
  curve(&EpochMetrics::train_loss, train);
  curve(&EpochMetrics::val_loss, val);
  // Legend.
  canvas.fill_rect(W - right - 130, top + 8, W - right - 114, top + 12, train);
  canvas.text(W - right - 108, top + 6, "train", ink);
  canvas.fill_rect(W - right - 130, top + 24, W - right - 114, top + 28, val);
  canvas.text(W - right - 108, top + 22, "validation", ink);
  canvas.save_png(path);
}

}  // namespace dfnf
