// The bad-input matrix (issue 6) for the readers and the config: every row gets a clear error
// naming the file, line or key, or a documented result. The pipeline rows (too few points,
// identical, collinear, offset clouds) are in infer/point_cloud_filter_test.cpp.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "core/config_node.h"
#include "core/error.h"
#include "data/dataset_config.h"
#include "fixtures.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("bad input matrix: readers", "[io][errors]") {
  test::TempDir dir;
  SECTION("a PLY header without data: zero points is an error naming the file") {
    test::write_text(dir.file("h.ply"), "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("h.ply")), Contains("h.ply") && Contains("no points"));
  }
  SECTION("a PLY header that promises vertices it does not hold") {
    test::write_text(dir.file("p.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("p.ply")), Contains("p.ply"));
  }
  SECTION("an OFF header only") {
    test::write_text(dir.file("h.off"), "OFF\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("h.off")), Contains("h.off"));
  }
  SECTION("Inf coordinates") {
    test::write_text(dir.file("i.xyz"), "0 0 0\n1 inf 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("i.xyz")), Contains("i.xyz:2") && Contains("finite"));
    test::write_text(dir.file("i.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n-inf 1 0\n3 0 1 2\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("i.off")), Contains("i.off:5"));
  }
  SECTION("mixed line endings read as plain lines") {
    test::write_text(dir.file("m.xyz"), "0 0 0\r\n1 0 0\n0 1 0\r\n\r\n0 0 1");
    const PointCloud cloud = read_point_cloud(dir.file("m.xyz"));
    REQUIRE(cloud.size() == 4);
    CHECK(cloud.points[3] == Vec3(0, 0, 1));
    test::write_text(dir.file("m.off"), "OFF\r\n3 1 0\r\n0 0 0\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
    CHECK(read_mesh(dir.file("m.off")).faces.size() == 1);
  }
  SECTION("a non-numeric token names its line") {
    test::write_text(dir.file("t.xyz"), "0 0 0\n1 0 0\n0 one 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("t.xyz")), Contains("t.xyz:3"));
    test::write_text(dir.file("t.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("t.obj")), Contains("t.obj:4"));
  }
  SECTION("an OBJ face index out of range") {
    test::write_text(dir.file("f.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("f.obj")), Contains("f.obj:4"));
  }
  SECTION("PLY rows beyond the declared count are an error naming the file") {
    test::write_text(dir.file("x.ply"), "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("x.ply")), Contains("x.ply:10") && Contains("beyond the 2 records"));
    PointCloud two;
    two.points = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
    write_point_cloud(dir.file("b.ply"), two);
    { std::ofstream(dir.file("b.ply"), std::ios::app | std::ios::binary) << std::string(24, '\0'); }
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("b.ply")), Contains("b.ply") && Contains("24 bytes follow"));
  }
  SECTION("a concave polygon is triangulated inside the face") {
    // An L-shaped hexagon: the fan from vertex 0 would cover the missing corner.
    test::write_text(dir.file("l.off"), "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 4 5 0 1 2 3\n");
    const TriangleMesh mesh = read_mesh(dir.file("l.off"));
    REQUIRE(mesh.faces.size() == 4);
    double area = 0;
    for (const auto& f : mesh.faces)
      area += 0.5 * (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]).norm();
    CHECK(area == Approx(3.0));  // the L's area; the fan from vertex 4, (1, 2), sums to 4
  }
  SECTION("a UTF-8 byte-order mark is accepted") {
    test::write_text(dir.file("bom.xyz"), "\xEF\xBB\xBF" "0 0 0\n1 0 0\n");
    CHECK(read_point_cloud(dir.file("bom.xyz")).size() == 2);
    test::write_text(dir.file("bom.off"), "\xEF\xBB\xBF" "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    CHECK(read_mesh(dir.file("bom.off")).faces.size() == 1);
  }
  SECTION("a folder, a missing file, a compressed or binary .xyz say so") {
    std::filesystem::create_directories(dir.file("folder.xyz"));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("folder.xyz")), Contains("folder.xyz: is a folder"));
    REQUIRE_THROWS_WITH(read_mesh(dir.file("folder.xyz")), Contains("unknown mesh format"));
    std::filesystem::create_directories(dir.file("folder.off"));
    REQUIRE_THROWS_WITH(read_mesh(dir.file("folder.off")), Contains("folder.off: is a folder"));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("none.xyz")), Contains("none.xyz") && Contains("no such file"));
    test::write_text(dir.file("z.xyz"), std::string("\x1f\x8b\x08\x00rest", 8));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("z.xyz")), Contains("z.xyz") && Contains("gzip-compressed"));
    PointCloud two;
    two.points = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
    write_point_cloud(dir.file("bin.ply"), two);
    std::filesystem::copy_file(dir.file("bin.ply"), dir.file("bin.xyz"));
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("bin.xyz")), Contains("bin.xyz") && Contains("binary file"));
  }
  SECTION("coordinates too large for the geometry") {
    test::write_text(dir.file("huge.xyz"), "0 0 0\n1e300 0 0\n0 1e300 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("huge.xyz")), Contains("huge.xyz") && Contains("too large"));
  }
  SECTION("a cloud scaled far below the geometry's range") {
    test::write_text(dir.file("tiny.xyz"), "0 0 0\n1e-130 0 0\n0 1e-130 0\n");
    REQUIRE_THROWS_WITH(read_point_cloud(dir.file("tiny.xyz")), Contains("tiny.xyz") && Contains("span only"));
  }
  SECTION("coordinates offset by 1e6 read back exactly") {
    test::write_text(dir.file("g.xyz"), "1000000.125 2000000.25 3.5\n1000001.125 2000000.25 3.5\n");
    const PointCloud cloud = read_point_cloud(dir.file("g.xyz"));
    CHECK(cloud.points[0] == Vec3(1000000.125, 2000000.25, 3.5));
  }
}

TEST_CASE("bad input matrix: YAML", "[core][config][errors]") {
  test::TempDir dir;
  SECTION("a wrong type") {
    test::write_text(dir.file("w.yaml"), "sampling:\n  num_points: many\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("w.yaml")), Contains("w.yaml") && Contains("sampling.num_points"));
  }
  SECTION("an unknown key") {
    test::write_text(dir.file("u.yaml"), "dataset:\n  sead: 3\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("u.yaml")), Contains("u.yaml") && Contains("dataset.sead"));
  }
  SECTION("a repeated key") {
    test::write_text(dir.file("d.yaml"), "sampling:\n  num_points: 5000\n  num_points: 20\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("d.yaml")),
                        Contains("d.yaml") && Contains("sampling.num_points") && Contains("line 3"));
  }
  SECTION("a size below the minimum") {
    test::write_text(dir.file("s.yaml"), "sampling:\n  num_points: 10\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("s.yaml")), Contains("sampling.num_points") && Contains("16"));
  }
  SECTION("a negative size") {
    test::write_text(dir.file("n.yaml"), "sampling:\n  num_points: -5\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("n.yaml")), Contains("n.yaml") && Contains("sampling.num_points"));
  }
}
