#pragma once
/// \file
/// One training (or test) cloud made from a mesh: the clean samples, the noisy cloud and the
/// labels of every noisy point (docs/method.md, "Ground truth").
///
/// Pipeline, per mesh:  weld coincident vertices (polygon soups) → rotate the mesh by a random R → sample N points by area (GT normal =
/// face normal) → detect sharp vertices and edges → keep those that are creases at the
/// sampling's scale (ground_truth/resolved_creases.h).  Per noise level:  add N(0, σ²I) with
/// σ = level·D, D = the bounding-box diagonal of the *unrotated* mesh (the diagonal of a
/// rotated box would change with R) → r_avg of the noisy cloud → Ψ sampled at r_avg/2 →
/// labels. Point i of the noisy cloud is clean sample i plus noise (its "source" sample).
#include <cstdint>
#include <memory>
#include <string>

#include "core/triangle_mesh.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "ground_truth/point_labels.h"
#include "ground_truth/sample_mesh.h"
#include "ground_truth/sharp_set.h"
#include "ground_truth/virtual_scan.h"

namespace dfnf {

struct GroundTruthParams {
  SamplingParams sampling;
  SharpSetParams sharp;
  AverageSpacingParams spacing;
  LabelParams labels;
  /// The crease test (ground_truth/resolved_creases.h): its radius, × the clean samples'
  /// r_avg; 0 keeps every mesh-level sharp feature, as the paper does.
  double crease_scale = 3.0;
  double crease_min_length = 5.0;  ///< the shortest feature curve kept, × the clean samples' r_avg
  bool rotate = true;  ///< apply a random rotation (training augmentation, paper §7.1)
  /// scan.viewpoints > 0: a virtual scan (ground_truth/virtual_scan.h) instead of plain area
  /// sampling. The clean samples are those of sampling.num_points area samples that the
  /// viewpoints see, and each noise level's σ goes along their lines of sight. Its `samples`,
  /// `seed` and `range_noise` are ignored (sampling's and the levels' hold).
  VirtualScanParams scan = no_virtual_scan();
  int threads = 0;
};

/// What is shared by all noise levels of one mesh.
struct MeshGroundTruth {
  std::string name;
  TriangleMesh mesh;          ///< rotated by `rotation`
  Mat3 rotation = Mat3::Identity();
  double diagonal = 0;        ///< D, of the unrotated mesh
  SurfaceSamples clean;       ///< in the rotated frame
  Normals sight;              ///< a virtual scan's unit line of sight per clean sample; else empty
  std::unique_ptr<KdTree> clean_tree;
  SharpFeatures sharp;        ///< after the crease test when crease_scale > 0
  double clean_spacing = 0;   ///< r_avg of the clean samples
  uint64_t seed = 0;
};

struct LabeledCloud {
  double level = 0;  ///< σ / D
  double sigma = 0;
  double r_avg = 0;
  uint64_t noise_seed = 0;
  Points noisy;
  size_t sharp_points = 0;  ///< |Ψ|
  PointLabels labels;
};

/// Throws dfnf::Error for a mesh without area or with fewer samples than r_avg needs.
MeshGroundTruth prepare_mesh_ground_truth(const std::string& name, TriangleMesh mesh, uint64_t seed,
                                          const GroundTruthParams& params = {});

/// `level` ≥ 0 is σ / D (0.01 = 1 %). Deterministic in (ground truth, level, noise_seed).
LabeledCloud make_labeled_cloud(const MeshGroundTruth& truth, double level, uint64_t noise_seed,
                                const GroundTruthParams& params = {});

/// A seed for one purpose derived from a base seed and a name (FNV-1a, then SplitMix64), so
/// that adding a mesh to a split does not change the others' data.
uint64_t derive_seed(uint64_t base, const std::string& name, uint64_t purpose);

}  // namespace dfnf
