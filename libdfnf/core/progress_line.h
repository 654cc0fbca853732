#pragma once
/// \file
/// Progress of a long computation on one line of stderr: a bar, the share done, what it is
/// doing and the time left. On a terminal the line is redrawn in place, at most 5 times a
/// second; otherwise (a log file, CI) one plain line is printed every `log_interval` seconds,
/// so that a log shows the progress without thousands of lines. clear() wipes the line before
/// a log message is printed, so that messages never run over the bar.
#include <chrono>
#include <cstdio>
#include <string>

namespace dfnf {

class ProgressLine {
 public:
  /// `label` leads the line. `stream` defaults to stderr; `terminal` to whether it is one.
  explicit ProgressLine(std::string label, double log_interval = 5.0, std::FILE* stream = nullptr, int terminal = -1);

  /// `fraction` of the whole in [0, 1], `detail` ("pass 2/7: normals"), `eta_seconds` (< 0: unknown).
  void update(double fraction, const std::string& detail, double eta_seconds);
  /// On a terminal, wipes the drawn line; the next update() draws it again.
  void clear();
  /// Ends the line with `summary` ("done in 23s").
  void finish(const std::string& summary);

  /// "1h02m", "3m20s", "12s"; "?" for a negative or non-finite time.
  static std::string format_duration(double seconds);

  /// The line update() prints, without control characters.
  static std::string format(const std::string& label, double fraction, const std::string& detail, double eta_seconds);

 private:
  std::string label_;
  double log_interval_;
  std::FILE* stream_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace dfnf
