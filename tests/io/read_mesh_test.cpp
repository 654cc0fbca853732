#include "io/read_mesh.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("OFF, OBJ and PLY meshes read the same, polygons triangulated", "[io]") {
  test::TempDir dir;
  test::write_text(dir.file("q.off"), "OFF\n# a quad and a triangle\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n");
  test::write_text(dir.file("q.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\nf 1/1/1 2/2/2 3/3/3 4/4/4\nf -5 -4 -1\n");
  test::write_text(dir.file("q.ply"),
                   "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n4 0 1 2 3\n3 0 1 4\n");
  for (const char* name : {"q.off", "q.obj", "q.ply"}) {
    INFO(name);
    const TriangleMesh mesh = read_mesh(dir.file(name));
    REQUIRE(mesh.vertices.size() == 5);
    REQUIRE(mesh.faces.size() == 3);
    CHECK(mesh.faces[0] == std::array<int, 3>{0, 1, 2});
    CHECK(mesh.faces[1] == std::array<int, 3>{0, 2, 3});
    CHECK(mesh.faces[2] == std::array<int, 3>{0, 1, 4});
  }
}

TEST_CASE("meshes round-trip exactly through OFF and PLY", "[io]") {
  test::TempDir dir;
  TriangleMesh mesh = test::make_icosphere(1);
  for (const char* name : {"s.off", "s.ply"}) {
    write_mesh(dir.file(name), mesh);
    const TriangleMesh back = read_mesh(dir.file(name));
    CHECK(back.vertices == mesh.vertices);
    CHECK(back.faces == mesh.faces);
  }
}

TEST_CASE("every real test and training mesh loads", "[io][data]") {
  for (const char* name : {"fandisk", "dino", "sphere966", "boeing", "mpi", "bear", "octahedron"}) {
    INFO(name);
    const TriangleMesh mesh = read_mesh(test::real_mesh_path(name));
    CHECK(mesh.vertices.size() > 3);
    CHECK(mesh.faces.size() > 3);
  }
}

TEST_CASE("malformed meshes give errors naming the file and line", "[io][errors]") {
  test::TempDir dir;
  SECTION("wrong face index") {
    test::write_text(dir.file("w.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("w.off")), Contains("w.off:6") && Contains("index 7"));
    test::write_text(dir.file("w.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("w.obj")), Contains("w.obj:4") && Contains("out of range"));
  }
  SECTION("empty file") {
    test::write_text(dir.file("e.off"), "");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("e.off")), Contains("e.off") && Contains("empty"));
  }
  SECTION("truncated OFF") {
    test::write_text(dir.file("t.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("t.off")), Contains("t.off") && Contains("2 of 4 vertices"));
  }
  SECTION("NaN vertex") {
    test::write_text(dir.file("n.off"), "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("n.off")), Contains("n.off:4") && Contains("finite"));
  }
  SECTION("not a number") {
    test::write_text(dir.file("x.off"), "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("x.off")), Contains("x.off:4") && Contains("'zero' is not a number"));
  }
  SECTION("PLY face index out of range") {
    test::write_text(dir.file("f.ply"),
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    REQUIRE_THROWS_WITH(read_mesh(dir.file("f.ply")), Contains("f.ply") && Contains("face 0") && Contains("index 3"));
  }
}
