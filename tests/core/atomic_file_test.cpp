#include "core/atomic_file.h"

#include <catch2/catch.hpp>

#include <filesystem>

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
