#include "ground_truth/relief_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace dfnf {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("relief shape: " + what);
}

// Centred on its box centre and scaled to a box diagonal of 1.
void normalize_box(TriangleMesh& mesh) {
  Vec3 lower = mesh.vertices.front(), upper = lower;
  for (const Vec3& v : mesh.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  const Vec3 centre = 0.5 * (lower + upper);
  const double scale = 1.0 / (upper - lower).norm();
  for (Vec3& v : mesh.vertices) v = (v - centre) * scale;
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  Vec3 d;
  do d = Vec3(gauss(rng), gauss(rng), gauss(rng));
  while (d.norm() < 1e-9);
  return d.normalized();
}

// The unit icosphere: an icosahedron whose faces are split in four `subdivisions` times, the
// new vertices pushed onto the sphere.
TriangleMesh icosphere(int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleMesh mesh;
  for (const auto& [a, b] : {std::pair{-1.0, t}, {1.0, t}, {-1.0, -t}, {1.0, -t}}) {
    mesh.vertices.emplace_back(a, b, 0);
  }
  for (const auto& [a, b] : {std::pair{-1.0, t}, {1.0, t}, {-1.0, -t}, {1.0, -t}}) mesh.vertices.emplace_back(0, a, b);
  for (const auto& [a, b] : {std::pair{-1.0, t}, {1.0, t}, {-1.0, -t}, {1.0, -t}}) mesh.vertices.emplace_back(b, 0, a);
  for (Vec3& v : mesh.vertices) v.normalize();
  mesh.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> middle;
    const auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const auto found = middle.find(key);
      if (found != middle.end()) return found->second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      const int index = static_cast<int>(mesh.vertices.size()) - 1;
      middle.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> faces;
    faces.reserve(mesh.faces.size() * 4);
    for (const auto& f : mesh.faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({f[1], bc, ab});
      faces.push_back({f[2], ca, bc});
      faces.push_back({ab, bc, ca});
    }
    mesh.faces = std::move(faces);
  }
  return mesh;
}

}  // namespace

TriangleMesh make_bumpy_sphere(const BumpySphereParams& p) {
  require(p.subdivisions >= 0 && p.subdivisions <= 8, "subdivisions must be in [0, 8]");
  require(p.bumps >= 0, "bumps must be 0 or more");
  require(p.bump_height >= 0 && p.bump_height < 0.5, "bump_height must be in [0, 0.5)");
  require(p.bump_width > 0, "bump_width must be positive");
  TriangleMesh mesh = icosphere(p.subdivisions);
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> height(0.5, 1.0);
  std::vector<std::pair<Vec3, double>> bumps;
  for (int k = 0; k < p.bumps; ++k) {
    const Vec3 centre = random_direction(rng);
    bumps.emplace_back(centre, (k % 2 == 0 ? 1 : -1) * p.bump_height * height(rng));
  }
  for (Vec3& v : mesh.vertices) {
    double radius = 1;
    for (const auto& [centre, h] : bumps) {
      const double angle = std::acos(std::clamp(v.dot(centre), -1.0, 1.0));
      radius += h * std::exp(-angle * angle / (2 * p.bump_width * p.bump_width));
    }
    v *= radius;
  }
  normalize_box(mesh);
  return mesh;
}

TriangleMesh make_engraved_plate(const EngravedPlateParams& p) {
  require(p.cells >= 2, "cells must be 2 or more");
  require(p.grooves >= 0, "grooves must be 0 or more");
  require(p.groove_width > 0, "groove_width must be positive");
  require(p.dome >= 0 && p.groove_depth >= 0, "dome and groove_depth must be 0 or more");
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Groove {
    bool circle;
    Vec3 point, direction;  // a line's point and unit normal in the plane; a circle's centre
    double radius;
  };
  std::vector<Groove> grooves;
  for (int k = 0; k < p.grooves; ++k) {
    const double angle = 2 * M_PI * unit(rng);
    const Vec3 point(0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3, 0);
    grooves.push_back({k % 2 == 1, point, Vec3(std::cos(angle), std::sin(angle), 0), 0.1 + 0.2 * unit(rng)});
  }
  TriangleMesh mesh;
  const int n = p.cells;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = static_cast<double>(i) / n - 0.5, y = static_cast<double>(j) / n - 0.5;
      double z = p.dome * (1 - (x * x + y * y) / 0.5);
      for (const Groove& g : grooves) {
        const Vec3 at(x, y, 0);
        const double distance = g.circle ? std::abs((at - g.point).norm() - g.radius) : std::abs(g.direction.dot(at - g.point));
        z -= p.groove_depth * std::exp(-distance * distance / (2 * p.groove_width * p.groove_width));
      }
      mesh.vertices.emplace_back(x, y, z);
    }
  const auto vertex = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.faces.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      mesh.faces.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
    }
  normalize_box(mesh);
  return mesh;
}

}  // namespace dfnf
