#pragma once
// Small helpers shared by the benchmarks.
#include <chrono>
#include <fstream>
#include <string>

#include "core/triangle_mesh.h"
#include "ground_truth/sample_mesh.h"
#include "io/read_mesh.h"
#include "noise/gaussian_noise.h"

namespace dfnf::bench {

/// `points` area samples of the mesh at `mesh_path` with Gaussian noise σ = level·D (fixed seeds).
inline Points make_noisy_cloud(const std::string& mesh_path, size_t points, double level) {
  const TriangleMesh mesh = read_mesh(mesh_path);
  return add_gaussian_noise(sample_mesh_by_area(mesh, {points, 1}).points, level * bounding_box_diagonal(mesh.vertices), 2);
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace dfnf::bench
