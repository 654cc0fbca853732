#pragma once
/// \file
/// A one-line progress bar on stderr for long loops: epoch, a bar, samples/s, loss and ETA.
/// On a terminal it redraws in place; otherwise (logs, CI) it prints nothing until finish(),
/// so that a log gets one line per epoch instead of thousands.
#include <chrono>
#include <string>

namespace dfnf {

class ProgressBar {
 public:
  /// `total` steps in this bar; `label` leads the line ("epoch 3/100").
  ProgressBar(std::string label, long total, bool enabled = true);
  /// After `done` steps: throughput, the latest loss and the remaining time of the whole job.
  void update(long done, double samples_per_s, double loss, double eta_seconds);
  /// Ends the line (on a terminal) with a summary.
  void finish(const std::string& summary);

  /// "1h02m", "3m20s", "12s".
  static std::string format_duration(double seconds);

 private:
  std::string label_;
  long total_;
  bool interactive_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace dfnf
