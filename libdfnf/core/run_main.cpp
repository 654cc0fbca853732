#include "core/run_main.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <csignal>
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
