#include "core/run_main.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/runtime.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

// What run_main logs for `body`, and its exit code.
std::pair<int, std::string> logged(const std::function<int()>& body) {
  std::ostringstream text;
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(text)));
  const int code = run_main("the task", body);
  spdlog::set_default_logger(previous);
  return {code, text.str()};
}

}  // namespace

TEST_CASE("run_main turns every exception into one line and exit code 1", "[core][errors]") {
  CHECK(logged([] { return kExitOk; }).first == kExitOk);
  const auto [code, text] = logged([]() -> int { throw Error("a.ply: bad header"); });
  CHECK(code == kExitError);
  CHECK_THAT(text, Contains("a.ply: bad header"));
  // LibTorch's allocator failure: the size asked for, not a backtrace.
  const auto [oom_code, oom] = logged([]() -> int {
    throw std::runtime_error("[enforce fail at alloc_cpu.cpp:75] err == 0. DefaultCPUAllocator: can't allocate memory: "
                             "you tried to allocate 3221225472 bytes. Error code 12 (Cannot allocate memory)\nframe #0: ...");
  });
  CHECK(oom_code == kExitError);
  CHECK_THAT(oom, Contains("not enough memory for the task") && Contains("3.00 GiB"));
  CHECK_THAT(logged([]() -> int { throw std::bad_alloc(); }).second, Contains("not enough memory for the task"));
  const std::string other = logged([]() -> int { throw std::runtime_error("first line\nframe #0"); }).second;
  CHECK_THAT(other, Contains("the task failed: first line"));
  CHECK(other.find("frame #0") == std::string::npos);
}

TEST_CASE("an address-space limit too low for OpenBLAS is named before any work", "[core][errors]") {
  CHECK(dfnf::address_space_shortfall("dfnf-x", 1).empty());
#if defined(__SANITIZE_ADDRESS__)
  return;  // ASan's allocator cannot work under a 900 MB limit; the Release pass runs the rest
#endif
  // In a child, so that the limit does not outlive the check.
  int channel[2];
  REQUIRE(pipe(channel) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    close(channel[0]);
    struct rlimit limit {};
    getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = 900000ull * 1024;
    setrlimit(RLIMIT_AS, &limit);
    const std::string why = dfnf::address_space_shortfall("dfnf-x");
    const ssize_t written = write(channel[1], why.data(), why.size());
    _exit(written == static_cast<ssize_t>(why.size()) ? 0 : 1);
  }
  close(channel[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(channel[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<size_t>(n));
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(message.find("dfnf-x: the address-space limit (ulimit -v) is 900000 KiB") == 0);
  CHECK(message.find("1000000 KiB or more") != std::string::npos);
}
