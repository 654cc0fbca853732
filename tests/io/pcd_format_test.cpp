// PCD (io/pcd_format.h), PCL's own format: the headers PCL writes, packed colour, binary
// bodies, and dfnf's output read back the way PCL's PointXYZRGBNormal would read it.
#include "io/pcd_format.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/error.h"
#include "fixtures.h"
#include "io/point_cloud_io.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST_CASE("PCD ASCII as PCL writes it, with a packed rgb", "[io]") {
  test::TempDir dir;
  // PCL's documented example header; rgb is a float whose bits are the colour.
  test::write_text(dir.file("pcl.pcd"),
                   "# .PCD v.7 - Point Cloud Data file format\n"
                   "VERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                   "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                   "0.93773 0.33763 0 4.2108e+06\n"
                   "0.90805 0.35641 0 4.2108e+06\n"
                   "0.81915 0.32 0 4.2108e+06\n");
  const PointCloud cloud = read_point_cloud(dir.file("pcl.pcd"));
  REQUIRE(cloud.size() == 3);
  CHECK(cloud.points[1].x() == Approx(0.90805));
  CHECK_FALSE(cloud.viewpoint.has_value());  // PCL's default viewpoint says nothing
  // 4.2108e+06 as float has the bits 0x4A8080E0: red 0x80, green 0x80, blue 0xE0.
  CHECK(cloud.find_scalar("red")->values[0] == 0x80);
  CHECK(cloud.find_scalar("green")->values[0] == 0x80);
  CHECK(cloud.find_scalar("blue")->values[0] == 0xE0);
  CHECK(cloud.find_scalar("red")->type == ScalarType::UInt8);
}

TEST_CASE("PCD binary: normals, colour, a viewpoint and other fields round-trip", "[io]") {
  test::TempDir dir;
  PointCloud cloud;
  cloud.points = {{0.25, 1.5, -3}, {1e3, 2, 0.125}};
  cloud.normals = {{0, 0, 1}, {0.6, 0.8, 0}};
  cloud.set_scalar("red", std::vector<double>{255, 1}, ScalarType::UInt8);
  cloud.set_scalar("green", std::vector<double>{0, 2}, ScalarType::UInt8);
  cloud.set_scalar("blue", std::vector<double>{128, 3}, ScalarType::UInt8);
  cloud.set_scalar("quality", std::vector<double>{0.75, 0.125});
  cloud.set_scalar("label", std::vector<double>{1, 0}, ScalarType::UInt8);
  cloud.viewpoint = Vec3(10, -5, 2);
  write_point_cloud(dir.file("out.pcd"), cloud);
  const std::string bytes = read_all(dir.file("out.pcd"));
  // PointXYZRGBNormal's layout: float coordinates and normals, rgb packed in 4 bytes.
  CHECK_THAT(bytes, Contains("FIELDS x y z normal_x normal_y normal_z rgb quality label\n"));
  CHECK_THAT(bytes, Contains("SIZE 4 4 4 4 4 4 4 4 1\nTYPE F F F F F F F F U\n"));
  CHECK_THAT(bytes, Contains("VIEWPOINT 10 -5 2 1 0 0 0\n"));
  const PointCloud back = read_point_cloud(dir.file("out.pcd"));
  REQUIRE(back.size() == 2);
  CHECK(back.points == cloud.points);  // all exact in float
  CHECK(back.normals[1].x() == Approx(0.6));
  CHECK(back.viewpoint == cloud.viewpoint);
  for (const char* name : {"red", "green", "blue", "quality", "label"}) {
    INFO(name);
    CHECK(back.find_scalar(name)->values == cloud.find_scalar(name)->values);
    CHECK(back.find_scalar(name)->type == cloud.find_scalar(name)->type);
  }
  SECTION("double on request") {
    write_point_cloud(dir.file("d.pcd"), cloud, {true, CoordinatePrecision::Double});
    CHECK_THAT(read_all(dir.file("d.pcd")), Contains("SIZE 8 8 8 8 8 8 4 4 1\n"));
  }
  SECTION("a truncated body") {
    test::write_text(dir.file("t.pcd"), bytes.substr(0, bytes.size() - 5));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("t.pcd")), Contains("t.pcd") && Contains("truncated"));
  }
}

TEST_CASE("PCD errors name the file and the line or point", "[io][errors]") {
  test::TempDir dir;
  const std::string head = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n";
  SECTION("compressed bodies are refused with the conversion to use") {
    test::write_text(dir.file("c.pcd"), head + "POINTS 2\nDATA binary_compressed\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("c.pcd")), Contains("c.pcd:9") && Contains("pcl_convert_pcd_ascii_binary"));
  }
  SECTION("NaN points of an organised cloud") {
    test::write_text(dir.file("n.pcd"), head + "POINTS 2\nDATA ascii\n0 0 0\nnan nan nan\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("n.pcd")), Contains("n.pcd") && Contains("point 1") &&
                                                                  Contains("removeNaNFromPointCloud"));
  }
  SECTION("POINTS disagrees with WIDTH × HEIGHT") {
    test::write_text(dir.file("p.pcd"), head + "POINTS 3\nDATA ascii\n0 0 0\n1 1 1\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("p.pcd")), Contains("p.pcd") && Contains("WIDTH"));
  }
  SECTION("a SIZE line of the wrong length") {
    test::write_text(dir.file("s.pcd"), "FIELDS x y z\nSIZE 4 4\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("s.pcd")), Contains("s.pcd:2") && Contains("SIZE"));
  }
  SECTION("a short ASCII row") {
    test::write_text(dir.file("r.pcd"), head + "POINTS 2\nDATA ascii\n0 0 0\n1 1\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("r.pcd")), Contains("r.pcd:11"));
  }
}
