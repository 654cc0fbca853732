#include "ground_truth/procedural_cad.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "ground_truth/sharp_set.h"

using namespace dfnf;

namespace {

constexpr int kSeeds = 20;
constexpr double kPi = 3.14159265358979323846;

// The shapes of seeds 1..kSeeds, generated once for all the test cases below.
const std::vector<ProceduralCad>& sample_shapes() {
  static const std::vector<ProceduralCad> shapes = [] {
    std::vector<ProceduralCad> out;
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) out.push_back(make_procedural_cad(seed));
    return out;
  }();
  return shapes;
}

std::vector<TriangleMesh> sample_meshes() {
  std::vector<TriangleMesh> meshes;
  for (const ProceduralCad& shape : sample_shapes()) meshes.push_back(shape.mesh);
  return meshes;
}

Vec3 face_normal(const TriangleMesh& m, const std::array<int, 3>& f) {
  return (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).normalized();
}

// Directed edge (u, v) -> the face that has it.
std::map<std::pair<int, int>, int> directed_edges(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (int i = 0; i < static_cast<int>(m.faces.size()); ++i)
    for (int c = 0; c < 3; ++c) {
      const auto inserted = edges.emplace(std::make_pair(m.faces[i][c], m.faces[i][(c + 1) % 3]), i).second;
      CHECK(inserted);  // no edge used twice the same way: manifold, consistently oriented
    }
  return edges;
}

// Interior angle of the solid at every edge, degrees in (0, 360): < 180 convex, > 180 concave.
std::vector<double> interior_angles_deg(const TriangleMesh& m) {
  std::vector<double> angles;
  const auto edges = directed_edges(m);
  for (const auto& [uv, f] : edges) {
    if (uv.first > uv.second) continue;
    const int g = edges.at({uv.second, uv.first});
    const Vec3 n = face_normal(m, m.faces[f]), k = face_normal(m, m.faces[g]);
    const double turn = std::acos(std::clamp(n.dot(k), -1.0, 1.0)) * 180 / kPi;
    int opposite = 0;  // g's vertex off the edge
    for (int v : m.faces[g])
      if (v != uv.first && v != uv.second) opposite = v;
    const bool concave = n.dot(m.vertices[opposite] - m.vertices[uv.first]) > 0;
    angles.push_back(concave ? 180 + turn : 180 - turn);
  }
  return angles;
}

double volume(const TriangleMesh& m) {
  double six_v = 0;
  for (const auto& f : m.faces) six_v += m.vertices[f[0]].dot(m.vertices[f[1]].cross(m.vertices[f[2]]));
  return six_v / 6;
}

}  // namespace

TEST_CASE("procedural CAD meshes are closed, oriented, unit-diagonal solids", "[ground_truth][procedural]") {
  for (const TriangleMesh& m : sample_meshes()) {
    REQUIRE(m.faces.size() >= 12);
    const auto edges = directed_edges(m);
    for (const auto& [uv, f] : edges) CHECK(edges.count({uv.second, uv.first}) == 1);  // closed
    // Vertex-manifold: walking from face to face around a vertex visits all its faces.
    std::vector<int> degree(m.vertices.size(), 0), neighbour(m.vertices.size(), -1);
    for (const auto& f : m.faces)
      for (int c = 0; c < 3; ++c) ++degree[f[c]], neighbour[f[c]] = f[(c + 1) % 3];
    for (int v = 0; v < static_cast<int>(m.vertices.size()); ++v) {
      REQUIRE(degree[v] >= 3);
      int steps = 0;
      for (int a = neighbour[v]; steps <= degree[v];) {  // face (v, a, b) -> the face with v -> b
        const auto& f = m.faces[edges.at({v, a})];
        const int c = f[0] == v ? 0 : f[1] == v ? 1 : 2;
        a = f[(c + 2) % 3];
        ++steps;
        if (a == neighbour[v]) break;
      }
      CHECK(steps == degree[v]);
    }
    CHECK(volume(m) > 0);  // outward
    Vec3 lo = m.vertices[0], hi = m.vertices[0];
    for (const Vec3& v : m.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    CHECK((hi - lo).norm() == Approx(1.0).margin(1e-12));
    CHECK(((hi + lo) / 2).norm() == Approx(0.0).margin(1e-12));
    double smallest_area = 1;
    for (const auto& f : m.faces)
      smallest_area = std::min(
          smallest_area, (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm() / 2);
    CHECK(smallest_area > 0);
  }
}

TEST_CASE("procedural CAD edges span convex 20°-160° and concave dihedral angles", "[ground_truth][procedural]") {
  double sharpest = 360, flattest_convex = 0, deepest_concave = 0;
  for (const TriangleMesh& m : sample_meshes())
    for (double a : interior_angles_deg(m)) {
      sharpest = std::min(sharpest, a);
      if (a < 165) flattest_convex = std::max(flattest_convex, a);  // beyond: a rim polygon's facets
      if (a > 195 && a < 360) deepest_concave = std::max(deepest_concave, a);
    }
  INFO("sharpest " << sharpest << "°, flattest convex crease " << flattest_convex << "°, deepest concave "
                   << deepest_concave << "°");
  CHECK(sharpest <= 25);
  CHECK(flattest_convex >= 155);
  CHECK(deepest_concave >= 260);
}

TEST_CASE("procedural CAD meshes have sharp edges", "[ground_truth][procedural]") {
  for (const TriangleMesh& m : sample_meshes()) {
    const SharpFeatures features = detect_sharp_features(m);
    CHECK(features.edges.size() >= 6);
    CHECK(!features.vertices.empty());
  }
}

TEST_CASE("procedural CAD: a seed gives one mesh, seeds give different meshes", "[ground_truth][procedural]") {
  const TriangleMesh again = make_procedural_cad_mesh(3);
  const TriangleMesh& first = sample_shapes()[2].mesh;
  CHECK(again.faces == first.faces);
  CHECK(again.vertices == first.vertices);  // bit for bit
  for (int i = 0; i + 1 < kSeeds; ++i) {
    const TriangleMesh &a = sample_shapes()[i].mesh, &b = sample_shapes()[i + 1].mesh;
    CHECK((a.vertices != b.vertices || a.faces != b.faces));
  }
  const ProceduralCad described = make_procedural_cad(3);
  CHECK(described.mesh.vertices == first.vertices);
  CHECK(!described.description.empty());
}

TEST_CASE("procedural CAD draws every primitive and both operations", "[ground_truth][procedural]") {
  std::string all;
  for (const ProceduralCad& shape : sample_shapes()) all += shape.description + "\n";
  INFO(all);
  for (const char* word : {"box", "cylinder", "cone", "frustum", "tri-prism", "quad-prism", "wedge", "hole", " + ", " - "})
    CHECK(all.find(word) != std::string::npos);
}

TEST_CASE("procedural CAD rejects parameters out of range", "[ground_truth][procedural]") {
  auto with = [](auto edit) {
    ProceduralCadParams p;
    edit(p);
    return p;
  };
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.min_primitives = 0; })), Error);
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.max_primitives = 1; })), Error);
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.min_segments = 2; })), Error);
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.max_wedge_angle_deg = 180; })), Error);
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.difference_probability = 1.5; })), Error);
  CHECK_THROWS_AS(make_procedural_cad_mesh(1, with([](auto& p) { p.max_attempts = 0; })), Error);
  CHECK_THROWS_WITH(make_procedural_cad_mesh(1, with([](auto& p) { p.min_face_height = 0; })),
                    Catch::Contains("min_face_height"));
}

TEST_CASE("procedural CAD throws when no draw can meet the contract", "[ground_truth][procedural]") {
  ProceduralCadParams impossible;
  impossible.min_face_height = 1.0;  // no triangle is that fat
  impossible.max_attempts = 2;
  CHECK_THROWS_WITH(make_procedural_cad_mesh(1, impossible), Catch::Contains("max_attempts"));
}
