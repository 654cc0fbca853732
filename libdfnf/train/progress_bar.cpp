#include "train/progress_bar.h"

#include "core/progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace dfnf {

ProgressBar::ProgressBar(std::string label, long total, bool enabled)
    : label_(std::move(label)), total_(total > 0 ? total : 1), interactive_(enabled && ::isatty(STDERR_FILENO)) {}

std::string ProgressBar::format_duration(double s) { return ProgressLine::format_duration(s); }

void ProgressBar::update(long done, double samples_per_s, double loss, double eta_seconds) {
  if (!interactive_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  constexpr int kWidth = 28;
  const int filled = static_cast<int>(kWidth * done / total_);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  std::fprintf(stderr, "\r%s [%s] %3ld%%  %7.0f samples/s  loss %.4g  ETA %s   ", label_.c_str(), bar.c_str(),
               100 * done / total_, samples_per_s, loss, format_duration(eta_seconds).c_str());
  std::fflush(stderr);
}

void ProgressBar::finish(const std::string& summary) {
  if (!interactive_) return;
  std::fprintf(stderr, "\r%s %s%*s\n", label_.c_str(), summary.c_str(), 20, "");
  std::fflush(stderr);
}

}  // namespace dfnf
