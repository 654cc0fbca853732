#include "core/run_main.h"

#include <spdlog/sinks/sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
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

// The default logger of every binary: information on stdout, warnings and errors on stderr,
// so that `> log` keeps the progress record and `2> errors` what went wrong. Installed before
// main(); a binary or a test may set its own logger after it.
class LevelSplitSink final : public spdlog::sinks::sink {
 public:
  void log(const spdlog::details::log_msg& message) override {
    (message.level >= spdlog::level::warn ? errors_ : information_)->log(message);
  }
  void flush() override {
    information_->flush();
    errors_->flush();
  }
  void set_pattern(const std::string& pattern) override {
    information_->set_pattern(pattern);
    errors_->set_pattern(pattern);
  }
  void set_formatter(std::unique_ptr<spdlog::formatter> formatter) override {
    information_->set_formatter(formatter->clone());
    errors_->set_formatter(std::move(formatter));
  }

 private:
  std::shared_ptr<spdlog::sinks::sink> information_ = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
  std::shared_ptr<spdlog::sinks::sink> errors_ = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
};

const bool kSplitLoggerInstalled = [] {
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("", std::make_shared<LevelSplitSink>()));
  return true;
}();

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
