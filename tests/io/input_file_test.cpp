#include "io/input_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("open_input_file names the cause of a failure", "[io][errors]") {
  test::TempDir dir;
  SECTION("a folder") {
    std::filesystem::create_directories(dir.file("d.xyz"));
    REQUIRE_THROWS_WITH(open_input_file(dir.file("d.xyz"), "point cloud file"),
                        Contains("d.xyz") && Contains("is a folder") && !Contains("empty"));
  }
  SECTION("a missing file") {
    REQUIRE_THROWS_WITH(open_input_file(dir.file("m.xyz"), "point cloud file"), Contains("m.xyz") && Contains("no such file"));
  }
  SECTION("a file without read permission") {
    test::write_text(dir.file("p.xyz"), "0 0 0\n");
    ::chmod(dir.file("p.xyz").c_str(), 0);
    if (::access(dir.file("p.xyz").c_str(), R_OK) == 0) SUCCEED("running as root: permissions are not enforced");
    else REQUIRE_THROWS_WITH(open_input_file(dir.file("p.xyz"), "point cloud file"), Contains("Permission denied"));
  }
  SECTION("gzip and binary content") {
    test::write_text(dir.file("g.xyz"), std::string("\x1f\x8b\x08\x00\x00\x00", 6));
    REQUIRE_THROWS_WITH(open_input_file(dir.file("g.xyz"), "point cloud file"), Contains("gzip-compressed"));
    test::write_text(dir.file("b.xyz"), std::string("\x01\x02\x00\x7f\x00\x00\x10", 7));
    REQUIRE_THROWS_WITH(open_input_file(dir.file("b.xyz"), "point cloud file"), Contains("is a binary file"));
    // A PLY body may be binary; only its compression is an error.
    CHECK_NOTHROW(open_input_file(dir.file("b.xyz"), "point cloud file", InputKind::MaybeBinary));
  }
  SECTION("a UTF-8 byte-order mark is skipped") {
    test::write_text(dir.file("u.xyz"), "\xEF\xBB\xBF" "1 2 3\n");
    std::ifstream in = open_input_file(dir.file("u.xyz"), "point cloud file");
    std::string first;
    in >> first;
    CHECK(first == "1");
  }
}

TEST_CASE("coordinates too large or a cloud too small for the geometry are an error naming the file", "[io][errors]") {
  CHECK_NOTHROW(check_coordinate_range({Vec3(1e100, 0, 0), Vec3(0, 1e100, 0)}, "a.xyz"));
  CHECK_NOTHROW(check_coordinate_range({Vec3(1e-100, 0, 0), Vec3(0, 1e-100, 0)}, "a.xyz"));
  CHECK_NOTHROW(check_coordinate_range({Vec3(5, 5, 5), Vec3(5, 5, 5)}, "a.xyz"));  // coinciding: said later
  REQUIRE_THROWS_WITH(check_coordinate_range({Vec3(0, 0, 0), Vec3(0, -1e120, 0)}, "a.xyz"),
                      Contains("a.xyz") && Contains("too large"));
  REQUIRE_THROWS_WITH(check_coordinate_range({Vec3(0, 0, 0), Vec3(0, -1e300, 0)}, "a.xyz"), Contains("too large"));
  CHECK_NOTHROW(check_coordinate_range({Vec3(1, 1, 1), Vec3(1, 1, 1 + 1e-15)}, "a.xyz"));
  REQUIRE_THROWS_WITH(check_coordinate_range({Vec3(0, 0, 0), Vec3(1e-130, 0, 0)}, "a.xyz"),
                      Contains("a.xyz") && Contains("span only"));
}
