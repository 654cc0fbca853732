#pragma once
/// \file
/// Area-weighted random sampling of a triangle mesh: the clean ground-truth cloud.
#include <cstdint>
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

struct SamplingParams {
  size_t num_points = 20000;  ///< the paper samples 10K-30K
  uint64_t seed = 1;
};

/// The clean cloud with its feature-preserving normals.
struct SurfaceSamples {
  Points points;           ///< N×3, on the mesh
  Normals normals;         ///< N×3, the normal of the face each sample lies on (paper §4, Fig. 4c)
  std::vector<int> faces;  ///< N, that face's index
};

/// Each sample picks a face with probability ∝ area, then a uniform point in it. The same seed
/// gives the same samples. Throws dfnf::Error if N is 0 or the mesh has no area.
SurfaceSamples sample_mesh_by_area(const TriangleMesh& mesh, const SamplingParams& params = {});

}  // namespace dfnf
