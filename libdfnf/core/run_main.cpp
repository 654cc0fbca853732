#include "core/run_main.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "core/atomic_file.h"
#include "core/error.h"

#ifndef DFNF_VERSION
#define DFNF_VERSION "unknown"
#endif

namespace dfnf {

namespace {

// LibTorch's messages carry a C++ backtrace after the first line; the user needs the first.
std::string first_line(const char* text) {
  std::string line = text ? text : "";
  const size_t end = line.find('\n');
  return end == std::string::npos ? line : line.substr(0, end);
}

// LibTorch's allocator reports running out of memory as a c10::Error whose text reads
// "... can't allocate memory: you tried to allocate N bytes ..."; "" when `text` is not that.
std::string out_of_memory_detail(const std::string& text) {
  if (text.find("can't allocate memory") == std::string::npos && text.find("DefaultCPUAllocator") == std::string::npos)
    return "";
  const std::string key = "tried to allocate ";
  const size_t at = text.find(key);
  if (at == std::string::npos) return "LibTorch could not allocate a buffer";
  const double bytes = std::strtod(text.c_str() + at + key.size(), nullptr);
  char detail[96];
  std::snprintf(detail, sizeof detail, "LibTorch could not allocate %.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return detail;
}

extern "C" void on_interrupt(int) {
  remove_temporary_files();
  ::_exit(kExitInterrupted);
}

}  // namespace

const char* version() { return DFNF_VERSION; }

std::string exit_codes_help() {
  return "Exit codes: 0 done, 1 error (bad input, an output that cannot be written, ...),\n"
         "            2 usage error (bad command line), 130 interrupted (SIGINT/SIGTERM).";
}

int run_main(const std::string& task, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
  } catch (const std::bad_alloc&) {
    spdlog::error("not enough memory for {}: try a smaller input or fewer threads (-j)", task);
  } catch (const std::exception& e) {
    if (const std::string detail = out_of_memory_detail(e.what()); !detail.empty())
      spdlog::error("not enough memory for {}: {}; try a smaller input or fewer threads (-j)", task, detail);
    else
      spdlog::error("{} failed: {}", task, first_line(e.what()));
  } catch (...) {
    spdlog::error("{} failed with an unknown error", task);
  }
  return kExitError;
}

void exit_on_interrupt() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

}  // namespace dfnf
