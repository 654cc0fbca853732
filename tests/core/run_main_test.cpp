#include "core/run_main.h"

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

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
