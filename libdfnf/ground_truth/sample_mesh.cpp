#include "ground_truth/sample_mesh.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "geometry/mesh_normals.h"

namespace dfnf {

SurfaceSamples sample_mesh_by_area(const TriangleMesh& mesh, const SamplingParams& params) {
  if (params.num_points == 0) throw Error("sampling: num_points must be positive");
  const std::vector<double> areas = compute_face_areas(mesh);
  std::vector<double> cumulative(areas.size());
  double total = 0;
  for (size_t f = 0; f < areas.size(); ++f) cumulative[f] = (total += areas[f]);
  if (!(total > 0) || !std::isfinite(total)) throw Error("sampling: the mesh has no surface area");
  const Normals face_normals = compute_face_normals(mesh);

  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  SurfaceSamples samples;
  samples.points.resize(params.num_points);
  samples.normals.resize(params.num_points);
  samples.faces.resize(params.num_points);
  for (size_t i = 0; i < params.num_points; ++i) {
    const double target = uniform(rng) * total;
    size_t f = static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    f = std::min(f, areas.size() - 1);
    while (areas[f] <= 0) f = (f + 1) % areas.size();  // never land on a zero-area face
    // Uniform in the triangle: the square-root trick.
    const double s = std::sqrt(uniform(rng)), t = uniform(rng);
    const auto& tri = mesh.faces[f];
    samples.points[i] = (1 - s) * mesh.vertices[tri[0]] + s * (1 - t) * mesh.vertices[tri[1]] +
                        s * t * mesh.vertices[tri[2]];
    samples.normals[i] = face_normals[f];
    samples.faces[i] = static_cast<int>(f);
  }
  return samples;
}

}  // namespace dfnf
