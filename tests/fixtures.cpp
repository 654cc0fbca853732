#include "fixtures.h"

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>

#include "data/build_dataset.h"
#include "data/dataset_config.h"

namespace dfnf::test {

TriangleMesh make_square(double s) {
  TriangleMesh mesh;
  mesh.vertices = {{-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}};
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

TriangleMesh make_cube(double s) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? s : -s, i & 2 ? s : -s, i & 4 ? s : -s);
  // Each face as a quad, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.faces.push_back({q[0], q[1], q[2]});
    mesh.faces.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

TriangleMesh make_cylinder(int segments, double radius, double half_height) {
  TriangleMesh mesh;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * M_PI * k / segments;
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -half_height);
    mesh.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), half_height);
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, -half_height);
  mesh.vertices.emplace_back(0, 0, half_height);
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    mesh.faces.push_back({b0, b1, t1});
    mesh.faces.push_back({b0, t1, t0});
    mesh.faces.push_back({bottom, b1, b0});
    mesh.faces.push_back({bottom + 1, t0, t1});
  }
  return mesh;
}

TriangleMesh make_wedge(double apex_deg, double length) {
  const double h = apex_deg * M_PI / 360.0;
  const double x = length * std::cos(h), y = length * std::sin(h), z = length / 2;
  TriangleMesh mesh;
  // Bottom (z = −z) then top: apex, leg at +h, leg at −h.
  for (double zz : {-z, z}) {
    mesh.vertices.emplace_back(0, 0, zz);
    mesh.vertices.emplace_back(x, y, zz);
    mesh.vertices.emplace_back(x, -y, zz);
  }
  mesh.faces = {{0, 1, 2}, {3, 5, 4},             // caps
                {0, 3, 4}, {0, 4, 1},             // the +h side
                {0, 2, 5}, {0, 5, 3},             // the −h side
                {1, 4, 5}, {1, 5, 2}};            // the far side
  return mesh;
}

TriangleMesh make_icosphere(int subdivisions, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh mesh;
  mesh.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  mesh.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]) / 2);
      return midpoint[key] = static_cast<int>(mesh.vertices.size() - 1);
    };
    std::vector<std::array<int, 3>> faces;
    for (const auto& f : mesh.faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({f[1], bc, ab});
      faces.push_back({f[2], ca, bc});
      faces.push_back({ab, bc, ca});
    }
    mesh.faces = std::move(faces);
  }
  for (auto& v : mesh.vertices) v = v.normalized() * radius;
  return mesh;
}

TempDir::TempDir() {
  std::random_device rd;
  path = std::filesystem::temp_directory_path() / ("dfnf-test-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("test fixture: cannot write " + path);
}

std::string real_mesh_path(const std::string& name) {
  const std::string path = default_meshes_dir() + "/" + name + ".off";
  if (!std::filesystem::exists(path))
    throw std::runtime_error(path + " not found: run datasets/get_meshes.sh (scripts/test.sh does)");
  return path;
}

}  // namespace dfnf::test

namespace dfnf::test {

std::string build_tiny_dataset(const std::string& folder, size_t points) {
  DatasetConfig config;
  config.split = std::string(DFNF_SOURCE_DIR) + "/datasets/splits/tiny.txt";
  config.output = folder;
  config.meshes_dir = std::filesystem::path(real_mesh_path("tetrahedron")).parent_path().string();
  config.noise_levels = {0.01};
  config.ground_truth.sampling.num_points = points;
  build_dataset(config);
  return folder + "/manifest.tsv";
}

}  // namespace dfnf::test
