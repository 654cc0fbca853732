// Text clouds (io/text_cloud.h) as other tools write them: Leica PTS, CloudCompare's CSV, XYZ
// with colour, and a column map for anything else.
#include "io/text_cloud.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"
#include "io/point_cloud_io.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
std::vector<std::string> field_names(const PointCloud& cloud) {
  std::vector<std::string> names;
  for (const auto& f : cloud.scalars) names.push_back(f.name);
  return names;
}
}  // namespace

TEST_CASE("Leica PTS: count lines, intensity and colour", "[io]") {
  test::TempDir dir;
  // Two scans in one file, each after its own count line, as Leica Cyclone exports them.
  test::write_text(dir.file("scan.pts"),
                   "3\n"
                   "1.5 2.25 -0.125 -1021 255 128 0\n"
                   "1.6 2.25 -0.125 -980 250 120 3\n"
                   "1.7 2.30 -0.120 12 10 20 30\n"
                   "1\n"
                   "9 9 9 2047 0 0 255\n");
  const PointCloud cloud = read_point_cloud(dir.file("scan.pts"));
  REQUIRE(cloud.size() == 4);
  CHECK_FALSE(cloud.has_normals());
  CHECK(cloud.points[0] == Vec3(1.5, 2.25, -0.125));
  CHECK(cloud.points[3] == Vec3(9, 9, 9));
  CHECK(field_names(cloud) == std::vector<std::string>{"intensity", "red", "green", "blue"});
  CHECK(cloud.find_scalar("intensity")->values == std::vector<double>{-1021, -980, 12, 2047});
  CHECK(cloud.find_scalar("red")->type == ScalarType::UInt8);
  CHECK(cloud.find_scalar("green")->values == std::vector<double>{128, 120, 20, 0});
  SECTION("x y z i and x y z r g b without a count line") {
    test::write_text(dir.file("i.pts"), "0 0 0 5\n1 0 0 6\n");
    CHECK(field_names(read_point_cloud(dir.file("i.pts"))) == std::vector<std::string>{"intensity"});
    test::write_text(dir.file("c.pts"), "0 0 0 1 2 3\n1 0 0 4 5 6\n");
    CHECK(field_names(read_point_cloud(dir.file("c.pts"))) == std::vector<std::string>{"red", "green", "blue"});
  }
  SECTION("a count line that does not match its block") {
    test::write_text(dir.file("short.pts"), "3\n0 0 0\n1 0 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("short.pts")), Contains("short.pts") && Contains("line 1") &&
                                                                      Contains("1 more points"));
    test::write_text(dir.file("long.pts"), "1\n0 0 0\n1 0 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("long.pts")), Contains("long.pts:3") && Contains("count line"));
  }
}

TEST_CASE("CSV: a header names the columns, CloudCompare's //X too", "[io]") {
  test::TempDir dir;
  test::write_text(dir.file("cc.csv"),
                   "//X,Y,Z,R,G,B,Nx,Ny,Nz,Scalar_field\n"
                   "0.5,1,2,10,20,30,0,0,1,0.25\n"
                   "0.5,1.5,2,11,21,31,0,1,0,1e-3\n");
  const PointCloud cloud = read_point_cloud(dir.file("cc.csv"));
  REQUIRE(cloud.size() == 2);
  REQUIRE(cloud.has_normals());
  CHECK(cloud.normals[1] == Vec3(0, 1, 0));
  CHECK(cloud.points[1] == Vec3(0.5, 1.5, 2));
  CHECK(field_names(cloud) == std::vector<std::string>{"red", "green", "blue", "Scalar_field"});
  CHECK(cloud.find_scalar("blue")->values == std::vector<double>{30, 31});
  CHECK(cloud.find_scalar("Scalar_field")->type == ScalarType::Float64);  // 1e-3 is not a float
  SECTION("semicolons, no header") {
    test::write_text(dir.file("s.csv"), "1;2;3\n4;5;6\n");
    CHECK(read_point_cloud(dir.file("s.csv")).points[1] == Vec3(4, 5, 6));
  }
  SECTION("a header without x is an error naming the line") {
    test::write_text(dir.file("bad.csv"), "a,b,c\n1,2,3\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("bad.csv")), Contains("bad.csv:1") && Contains("'x'"));
  }
  SECTION("an empty field") {
    test::write_text(dir.file("e.csv"), "x,y,z\n1,2,3\n1,,3\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("e.csv")), Contains("e.csv:3") && Contains("3 columns"));
  }
}

TEST_CASE("XYZ with colour is not read as normals, and a column map says what it is", "[io]") {
  test::TempDir dir;
  test::write_text(dir.file("rgb.xyz"), "0 0 0 255 128 0\n1 0 0 250 120 3\n");
  REQUIRE_THROWS_WITH(read_point_cloud(dir.file("rgb.xyz")),
                      Contains("rgb.xyz:1") && Contains("not a unit normal") && Contains("--columns"));
  const PointCloud cloud = read_point_cloud(dir.file("rgb.xyz"), {"x,y,z,r,g,b"});
  CHECK_FALSE(cloud.has_normals());
  CHECK(cloud.find_scalar("red")->values == std::vector<double>{255, 250});
  SECTION("skipped and named columns") {
    test::write_text(dir.file("m.txt"), "7 1 2 3 0.5\n8 4 5 6 0.25\n");
    const PointCloud m = read_point_cloud(dir.file("m.txt"), {"_, x, y, z, confidence"});
    CHECK(m.points[1] == Vec3(4, 5, 6));
    CHECK(field_names(m) == std::vector<std::string>{"confidence"});
  }
  SECTION("a bad column map") {
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("rgb.xyz"), {"x,y,r,g,b,z,q"}), Contains("--columns") && Contains("7"));
    REQUIRE_THROWS_WITH(check_column_map("x,y,nx,z"), Contains("all three normal columns"));
    REQUIRE_THROWS_WITH(check_column_map("x,y,z,x"), Contains("'x' is named twice"));
    REQUIRE_THROWS_WITH(check_column_map("x,y,z,9lives"), Contains("not a name"));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("c.ply"), {"x,y,z"}), Contains("text clouds"));
  }
  SECTION("four columns need a map") {
    test::write_text(dir.file("four.xyz"), "0 0 0 1\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("four.xyz")), Contains("four.xyz:1") && Contains("--columns"));
  }
}
