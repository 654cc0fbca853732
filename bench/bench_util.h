#pragma once
// Small helpers shared by the benchmarks.
#include <chrono>
#include <fstream>
#include <string>

namespace dfnf::bench {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A field of /proc/self/status in MiB ("VmHWM" = peak resident set, "VmRSS" = current).
inline double proc_status_mib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
    std::getline(in, key);
  }
  return -1;
}

}  // namespace dfnf::bench
