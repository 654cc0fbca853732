// The bad-input matrix (issue 6) for the readers and the config: every row gets a clear error
// naming the file, line or key, or a documented result. The pipeline rows (too few points,
// identical, collinear, offset clouds) are in infer/point_cloud_filter_test.cpp.
#include <catch2/catch.hpp>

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
  SECTION("a negative size") {
    test::write_text(dir.file("n.yaml"), "sampling:\n  num_points: -5\n");
    REQUIRE_THROWS_WITH(load_dataset_config(dir.file("n.yaml")), Contains("n.yaml") && Contains("sampling.num_points"));
  }
}
