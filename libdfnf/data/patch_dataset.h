#pragma once
/// \file
/// Patches for training, sampled on the fly from the labeled clouds of a dataset manifest
/// (data/build_dataset.h). Height maps are made per batch, in memory, on all threads, and
/// never stored.
///
/// Which points a model trains on: the classifier all points; the feature net feature points
/// (with ordered targets, only those that are not balance points: their dominant normal is a
/// coin toss; with pair targets all of them); the non-feature net non-feature points.
///
/// Targets per patch, in the patch's eigen-space (patch/patch_frame_labels.h): classifier (1, 0)
/// or (0, 1); feature net, ordered: (n1, n2); pair: (n1, n2, m) with m = 1 when the point's
/// surface-GT normal is n1's face (the nearer of the two by unoriented angle), else 0;
/// non-feature net: its surface-GT normal.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"
#include "ground_truth/point_labels.h"
#include "patch/height_map.h"

namespace dfnf {

class KdTree;

enum class PatchTask { Classify, FeatureNormals, NonFeatureNormals };

struct PatchDatasetParams {
  std::string manifest;
  PatchTask task = PatchTask::Classify;
  HeightMapParams height_map;
  int input_size = 48;             ///< 48, or 32 (bilinear resize)
  size_t patches_per_mesh = 2000;  ///< per training mesh per epoch
  size_t patches_per_epoch = 0;    ///< > 0: this many per epoch, from uniformly drawn meshes
  bool pair_targets = false;       ///< feature net: (n1, n2, m) targets and balance points kept
  std::vector<std::string> validation_meshes;
  std::string exclude_prefix;      ///< meshes whose name starts with this are not trained on ("": none)
  /// > 0: every training cloud also trains as a copy with its noise scaled by this,
  /// clean + s·(noisy − clean) row by row (the mesh's clean.ply), same labels. It stands for the
  /// nearly clean patches that the filter feeds the nets after its first passes. 0: none.
  double residual_noise_scale = 0;
  /// With copies: the share of each mesh's training patches drawn from them, in (0, 1]; the
  /// rest come from its noisy clouds.
  double residual_noise_share = 0.5;
  /// With copies: true copies only the clouds of meshes that have feature points (the manifest's
  /// `feature` column, any level), so shapes without creases train on their noisy clouds alone.
  bool residual_noise_featured_only = false;
  double validation_fraction = 0.1;  ///< used when validation_meshes is empty
  size_t validation_patches_per_mesh = 500;
  bool swap_axes = true, flip_axes = true;
  uint64_t seed = 1;
  int threads = 0;
};

struct PatchRef {
  uint32_t cloud = 0;
  uint32_t point = 0;
};

/// One batch: maps B×1×S×S, targets B×K, weights B (g(θ) for the classifier, else 1), all
/// float and contiguous, ready to wrap as tensors.
struct PatchBatch {
  size_t count = 0;
  int size = 0, targets_per_sample = 0;
  std::vector<float> maps, targets, weights;
};

class PatchDataset {
 public:
  /// Loads every cloud of the manifest. Throws dfnf::Error naming the manifest or cloud file
  /// when one is missing or malformed, a validation mesh is not in the manifest, or no
  /// training point is eligible for the task.
  explicit PatchDataset(const PatchDatasetParams& params);
  ~PatchDataset();

  /// The shuffled patches of one epoch: patches_per_mesh for every training mesh that has
  /// eligible points (or patches_per_epoch from uniformly drawn ones), each from a uniformly
  /// drawn noise level. A function of (seed, epoch).
  std::vector<PatchRef> epoch_patches(int epoch) const;
  /// A fixed set, validation_patches_per_mesh per validation mesh (or per mesh, held-out points).
  const std::vector<PatchRef>& validation_patches() const { return validation_; }

  /// Maps and labels of `count` patches. With `augment_keys` (count of them), patch b gets
  /// the frame augmentation drawn from (seed, augment_keys[b]): give each patch of an epoch
  /// its own key, so that a batch is the same however it is split across ranks. Null: none.
  void make_batch(const PatchRef* refs, size_t count, const uint64_t* augment_keys, PatchBatch& out) const;

  size_t training_meshes() const { return training_mesh_count_; }
  size_t patches_per_epoch() const;
  size_t clouds() const { return clouds_.size(); }
  int targets_per_sample() const;
  const PatchDatasetParams& params() const { return params_; }

 private:
  struct Cloud;
  std::unique_ptr<Cloud> residual_noise_copy(const Cloud& cloud, const Points& clean, const std::string& clean_path,
                                             double r_avg) const;
  PatchDatasetParams params_;
  std::vector<std::unique_ptr<Cloud>> clouds_;
  std::vector<std::vector<uint32_t>> training_clouds_of_mesh_;  ///< per training mesh: its noisy clouds' indices
  std::vector<std::vector<uint32_t>> residual_copies_of_mesh_;  ///< per training mesh: its residual-noise copies
  size_t training_mesh_count_ = 0;
  std::vector<PatchRef> validation_;
};

}  // namespace dfnf
