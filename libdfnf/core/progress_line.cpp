#include "core/progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace dfnf {

std::string ProgressLine::format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

ProgressLine::ProgressLine(std::string label, double log_interval, std::FILE* stream, int terminal)
    : label_(std::move(label)),
      log_interval_(log_interval),
      stream_(stream ? stream : stderr),
      terminal_(terminal >= 0 ? terminal != 0 : ::isatty(::fileno(stream ? stream : stderr)) != 0) {}

std::string ProgressLine::format(const std::string& label, double fraction, const std::string& detail, double eta) {
  constexpr int kWidth = 24;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  const int filled = static_cast<int>(kWidth * fraction);
  return fmt::format("{} [{}{}] {:3.0f} %  {}  ETA {}", label, std::string(filled, '#'), std::string(kWidth - filled, '.'),
                     100 * fraction, detail, format_duration(eta));
}

void ProgressLine::update(double fraction, const std::string& detail, double eta_seconds) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (last_ != std::chrono::steady_clock::time_point{} && since < (terminal_ ? 0.2 : log_interval_)) return;
  last_ = now;
  const std::string line = format(label_, fraction, detail, eta_seconds);
  if (terminal_) std::fprintf(stream_, "\r\033[K%s", line.c_str());
  else std::fprintf(stream_, "%s\n", line.c_str());
  drawn_ = terminal_;
  std::fflush(stream_);
}

void ProgressLine::clear() {
  if (!drawn_) return;
  std::fprintf(stream_, "\r\033[K");
  std::fflush(stream_);
  drawn_ = false;
  last_ = {};  // redraw at the next update
}

void ProgressLine::finish(const std::string& summary) {
  clear();
  std::fprintf(stream_, "%s %s\n", label_.c_str(), summary.c_str());
  std::fflush(stream_);
}

}  // namespace dfnf
