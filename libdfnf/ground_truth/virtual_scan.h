#pragma once
/// \file
/// A virtual scan of a mesh: what a scanner placed at a few viewpoints would capture, with the
/// mesh still there for the ground truth. Area samples of the mesh (sample_mesh_by_area) are
/// kept where some viewpoint sees them:
///   - the segment from the viewpoint to the sample crosses no other part of the mesh (the
///     first hit of the ray, through an AABB tree of the triangles, lies on the sample's face
///     or within `hit_tolerance` × the diagonal of the sample);
///   - the sample's face turns towards the viewpoint, at an incidence (the angle between its
///     normal and the line of sight) of at most `max_incidence_deg`: grazing samples are dropped.
/// The viewpoints lie on a sphere about the mesh's box centre, spread by a Fibonacci lattice.
/// Each kept sample is then moved along the line of sight of the first viewpoint that sees it
/// by Gaussian noise of σ = range_noise × the diagonal: range noise, not isotropic noise. The
/// result has holes where nothing sees the surface, a density that falls with incidence, and
/// anisotropic noise.
#include <cstdint>
#include <vector>

#include "core/triangle_mesh.h"

namespace dfnf {

struct VirtualScanParams {
  size_t samples = 40000;          ///< area samples drawn before the visibility test (≥ 1)
  int viewpoints = 6;              ///< scanner positions (≥ 1)
  double distance = 1.5;           ///< from the box centre, × the diagonal (> 0.5: outside the box)
  double max_incidence_deg = 75;   ///< larger incidences are dropped, in (0, 90)
  double range_noise = 0.005;      ///< σ along the line of sight, × the diagonal (≥ 0)
  double hit_tolerance = 1e-6;     ///< × the diagonal
  uint64_t seed = 1;               ///< the samples, then the noise
};

struct VirtualScan {
  Points clean;                 ///< the kept samples, on the mesh
  Points noisy;                 ///< the same, moved along their line of sight (add_range_noise)
  Normals sight;                ///< each kept sample's unit line of sight, from its viewpoint
  Normals normals;              ///< the face normal of each kept sample
  std::vector<int> faces;       ///< each kept sample's face
  std::vector<int> viewpoint;   ///< which viewpoint's line of sight moved it
  Points viewpoints;            ///< the scanner positions
};

/// Scanner parameters with no viewpoint: the dataset builder's "no virtual scan".
inline VirtualScanParams no_virtual_scan() {
  VirtualScanParams params;
  params.viewpoints = 0;
  return params;
}

/// Throws dfnf::Error for a mesh without area, no sample kept, or a parameter out of range.
VirtualScan virtual_scan(const TriangleMesh& mesh, const VirtualScanParams& params = {});

}  // namespace dfnf
