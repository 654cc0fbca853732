#include "io/point_cloud_io.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
PointCloud make_cloud() {
  PointCloud cloud;
  // Values that are not exact in float or in short decimals: the round trip must keep them.
  cloud.points = {{0.1, -2.0 / 3.0, 1e-17}, {123456789.123456789, 6.02e23, -0.0}, {M_PI, M_E, std::sqrt(2.0)}};
  cloud.normals = {{0, 0, 1}, {1 / std::sqrt(3.0), -1 / std::sqrt(3.0), 1 / std::sqrt(3.0)}, {0.6, 0.8, 0}};
  cloud.set_scalar("label", std::vector<double>{1, 0, 1}, ScalarType::UInt8);
  cloud.set_scalar("quality", std::vector<float>{0.123456f, 0.9f, 1e-7f});
  cloud.set_scalar("error", std::vector<float>{3.5f, -0.25f, 1.0f / 3.0f});
  // A scanner's own attributes, each of its own type: they must come back as they went in.
  cloud.set_scalar("red", std::vector<double>{255, 0, 17}, ScalarType::UInt8);
  cloud.set_scalar("intensity", std::vector<double>{65535, 0, 1234}, ScalarType::UInt16);
  cloud.set_scalar("offset", std::vector<double>{-32768, 5, -7}, ScalarType::Int16);
  cloud.set_scalar("gps_time", std::vector<double>{1.0 / 3.0, 4.2e8 + 0.123456789, -1e-300}, ScalarType::Float64);
  cloud.set_scalar("index", std::vector<double>{4294967295.0, 0, 16777217}, ScalarType::UInt32);
  return cloud;
}

void require_equal(const PointCloud& a, const PointCloud& b, bool scalars) {
  REQUIRE(a.size() == b.size());
  REQUIRE(b.normals.size() == a.normals.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a.points[i] == b.points[i]);
    if (a.has_normals()) CHECK(a.normals[i] == b.normals[i]);
  }
  if (!scalars) return;
  REQUIRE(a.scalars.size() == b.scalars.size());
  for (size_t s = 0; s < a.scalars.size(); ++s) {
    CHECK(a.scalars[s].name == b.scalars[s].name);
    CHECK(a.scalars[s].values == b.scalars[s].values);
    CHECK(a.scalars[s].type == b.scalars[s].type);
  }
}
}  // namespace

namespace {
std::string ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  return header;
}
}  // namespace

TEST_CASE("PLY properties keep their types, and integers are rounded and clamped", "[io]") {
  test::TempDir dir;
  PointCloud cloud = make_cloud();
  write_point_cloud(dir.file("c.ply"), cloud);
  const std::string header = ply_header(dir.file("c.ply"));
  for (const char* line : {"property double x", "property double nz", "property uchar label", "property float quality",
                           "property uchar red", "property ushort intensity", "property short offset",
                           "property double gps_time", "property uint index"})
    CHECK_THAT(header, Contains(line));
  cloud.set_scalar("red", std::vector<double>{300, -4, std::nan("")}, ScalarType::UInt8);
  cloud.set_scalar("offset", std::vector<double>{-1e9, 2.6, -2.6}, ScalarType::Int16);
  for (const bool binary : {true, false}) {
    write_point_cloud(dir.file("d.ply"), cloud, {binary});
    const PointCloud back = read_point_cloud(dir.file("d.ply"));
    CHECK(back.find_scalar("red")->values == std::vector<double>{255, 0, 0});
    CHECK(back.find_scalar("offset")->values == std::vector<double>{-32768, 3, -3});
  }
}

TEST_CASE("PLY with float coordinates: what PCL's typed loaders read", "[io]") {
  test::TempDir dir;
  const PointCloud cloud = make_cloud();
  for (const bool binary : {true, false}) {
    CloudWriteOptions options;
    options.binary = binary;
    options.precision = CoordinatePrecision::Float;
    write_point_cloud(dir.file("f.ply"), cloud, options);
    const std::string header = ply_header(dir.file("f.ply"));
    CHECK_THAT(header, Contains("property float x\nproperty float y\nproperty float z\n"));
    CHECK_THAT(header, Contains("property float nx\nproperty float ny\nproperty float nz\n"));
    const PointCloud back = read_point_cloud(dir.file("f.ply"));
    REQUIRE(back.size() == cloud.size());
    for (size_t i = 0; i < cloud.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        CHECK(back.points[i][k] == static_cast<double>(static_cast<float>(cloud.points[i][k])));
        CHECK(back.normals[i][k] == static_cast<double>(static_cast<float>(cloud.normals[i][k])));
      }
    CHECK(back.find_scalar("gps_time")->values == cloud.find_scalar("gps_time")->values);  // fields keep theirs
  }
}

TEST_CASE("point clouds round-trip exactly through PLY and XYZ", "[io]") {
  test::TempDir dir;
  const PointCloud cloud = make_cloud();
  SECTION("binary PLY") {
    write_point_cloud(dir.file("c.ply"), cloud);
    require_equal(cloud, read_point_cloud(dir.file("c.ply")), true);
  }
  SECTION("ASCII PLY") {
    write_point_cloud(dir.file("c.ply"), cloud, {/*binary=*/false});
    require_equal(cloud, read_point_cloud(dir.file("c.ply")), true);
  }
  SECTION("XYZ with normals") {
    write_point_cloud(dir.file("c.xyz"), cloud);
    require_equal(cloud, read_point_cloud(dir.file("c.xyz")), false);
  }
  SECTION("XYZ without normals") {
    PointCloud plain = cloud;
    plain.normals.clear();
    write_point_cloud(dir.file("c.xyz"), plain);
    const PointCloud back = read_point_cloud(dir.file("c.xyz"));
    CHECK_FALSE(back.has_normals());
    require_equal(plain, back, false);
  }
}

TEST_CASE("the vertices of OFF and OBJ files read as clouds", "[io]") {
  test::TempDir dir;
  test::write_text(dir.file("p.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0.5\n");
  test::write_text(dir.file("p.obj"), "# points\nv 0 0 0\nv 1 0 0\nv 0 1 0.5\n");
  for (const char* name : {"p.off", "p.obj"}) {
    const PointCloud cloud = read_point_cloud(dir.file(name));
    REQUIRE(cloud.size() == 3);
    CHECK(cloud.points[2] == Vec3(0, 1, 0.5));
  }
}

TEST_CASE("malformed point clouds give errors naming the file and line", "[io][errors]") {
  test::TempDir dir;
  SECTION("empty file") {
    test::write_text(dir.file("e.xyz"), "");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("e.xyz")), Contains("e.xyz") && Contains("empty"));
  }
  SECTION("NaN coordinate in XYZ") {
    test::write_text(dir.file("n.xyz"), "0 0 0\n1 nan 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("n.xyz")), Contains("n.xyz:2") && Contains("finite"));
  }
  SECTION("NaN coordinate in binary PLY") {
    PointCloud cloud = make_cloud();
    cloud.points[1].y() = std::nan("");
    write_point_cloud(dir.file("n.ply"), cloud);
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("n.ply")), Contains("n.ply") && Contains("vertex 1"));
  }
  SECTION("ragged XYZ") {
    test::write_text(dir.file("r.xyz"), "0 0 0\n1 2\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("r.xyz")), Contains("r.xyz:2"));
  }
  SECTION("truncated binary PLY") {
    write_point_cloud(dir.file("t.ply"), make_cloud());
    std::ifstream in(dir.file("t.ply"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    test::write_text(dir.file("t.ply"), bytes.substr(0, bytes.size() - 10));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("t.ply")), Contains("t.ply") && Contains("truncated") && Contains("record 2"));
  }
  SECTION("bad PLY header") {
    test::write_text(dir.file("h.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n1\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("h.ply")), Contains("h.ply:4") && Contains("flaot"));
  }
  SECTION("missing file and unknown extension") {
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("none.xyz")), Contains("none.xyz") && Contains("cannot open"));
    test::write_text(dir.file("c.las"), "x");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("c.las")), Contains("unknown point cloud format"));
  }
}

TEST_CASE("writes are atomic: a failed write leaves the old file", "[io]") {
  test::TempDir dir;
  PointCloud cloud = make_cloud();
  write_point_cloud(dir.file("c.ply"), cloud);
  PointCloud bad = cloud;
  bad.scalars[0].values.pop_back();  // inconsistent: the writer throws part-way
  REQUIRE_THROWS_AS(write_point_cloud(dir.file("c.ply"), bad), Error);
  require_equal(cloud, read_point_cloud(dir.file("c.ply")), true);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path)) files += entry.is_regular_file();
  CHECK(files == 1);  // no temporary left behind
}
