#include "core/atomic_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("check_writable passes for a writable folder and leaves nothing behind", "[core]") {
  test::TempDir dir;
  check_writable(dir.file("sub/out.ply"));
  CHECK(std::filesystem::is_directory(dir.path / "sub"));
  CHECK(std::filesystem::is_empty(dir.path / "sub"));
}

TEST_CASE("check_writable names the path that cannot be written", "[core][errors]") {
  test::TempDir dir;
  test::write_text(dir.file("file"), "x");
  // A folder that would have to be made inside a plain file.
  REQUIRE_THROWS_WITH(check_writable(dir.file("file/out.ply")), Contains("file/out.ply") && Contains("cannot write"));
  // /proc is not writable.
  REQUIRE_THROWS_WITH(check_writable("/proc/dfnf/out.ply"), Contains("/proc/dfnf/out.ply"));
}

TEST_CASE("remove_stale_temporaries removes only dfnf's own leftovers of dead runs", "[core]") {
  test::TempDir dir;
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a PID that no longer runs: a run killed with -9
  const std::string dead = std::to_string(child), self = std::to_string(::getpid());
  const auto an_hour_ago = std::filesystem::file_time_type::clock::now() - std::chrono::hours(1);
  for (const std::string& name : std::vector<std::string>{".dfnf-tmp-" + dead + "-0", ".dfnf-probe-" + dead + "-3", ".dfnf-tmp-" + self + "-9",
                                  ".dfnf-tmp-1-0", ".dfnf-tmp-notes", "dfnf-tmp-" + dead + "-0", "out.ply"}) {
    test::write_text(dir.file(name), "x");
    std::filesystem::last_write_time(dir.file(name), an_hour_ago);
  }
  test::write_text(dir.file(".dfnf-tmp-" + dead + "-1"), "new");  // newer than this process: not ours to judge
  CHECK(remove_stale_temporaries(dir.path.string()) == 2);
  CHECK(!std::filesystem::exists(dir.file(".dfnf-tmp-" + dead + "-0")));
  CHECK(!std::filesystem::exists(dir.file(".dfnf-probe-" + dead + "-3")));
  for (const std::string& kept : std::vector<std::string>{".dfnf-tmp-" + self + "-9", ".dfnf-tmp-1-0", ".dfnf-tmp-notes", "dfnf-tmp-" + dead + "-0",
                                  "out.ply", ".dfnf-tmp-" + dead + "-1"})
    CHECK(std::filesystem::exists(dir.file(kept)));
}
