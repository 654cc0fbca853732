#pragma once
/// \file
/// The training loop for one model (paper §5-6; docs/training.md, docs/learning.md).
///
/// Each epoch draws patches_per_mesh patches per training mesh (data/patch_dataset.h), makes
/// their height maps on the fly, in batches, with frame augmentation, and takes Adam steps on
/// the model's loss: the weighted l2 loss for the classifier, the l2 loss on eigen-space
/// labels for the normal nets. The lr is multiplied by lr_decay every lr_decay_every epochs.
/// After each epoch: validation (ValidationResult), then in run.output: checkpoint.pt (resume point), best.pt (best validation loss),
/// metrics.csv, loss.png and config.yaml.
///
/// Resume is exact: an epoch's patches and augmentations are functions of (seed, epoch, step),
/// and the checkpoint holds the step within the epoch, so an interrupted run continues with
/// the very batch it would have taken next.
#include <atomic>
#include <functional>
#include <string>

#include "data/patch_dataset.h"
#include "nn/checkpoint.h"
#include "nn/train_config.h"

namespace dfnf {

class Distributed;

struct TrainOptions {
  bool resume = false;                          ///< continue from run.output/checkpoint.pt if present
  Distributed* distributed = nullptr;           ///< null: a single process
  const std::atomic<bool>* stop = nullptr;      ///< set (e.g. by SIGINT) to checkpoint and return
  bool progress = true;                         ///< draw a progress bar on a terminal
  std::function<void(long step, double loss)> on_step;  ///< after every optimizer step (global loss)
  std::function<void(Model& model)> on_done;            ///< with the trained model, before returning
};

struct TrainResult {
  TrainState state;
  bool finished = false;     ///< all epochs done
  bool interrupted = false;  ///< stopped by the stop flag, max_steps or max_minutes
  std::string checkpoint;    ///< path of the last checkpoint written (rank 0)
};

/// Throws dfnf::Error for a bad dataset, an unreadable checkpoint, or one whose config does
/// not match (a different model kind or network shape).
TrainResult train_model(const TrainConfig& config, const TrainOptions& options = {});

/// The evaluation the trainer runs after each epoch, over the validation patches.
struct ValidationResult {
  double loss = 0;
  /// Classifier: the threshold chosen on validation (the highest recall at precision ≥ 0.85,
  /// else the highest F1) and the precision and recall there.
  double threshold = 0, precision = 0, recall = 0;
  double rms_angle_deg = 0;          ///< normal nets: the first normal against the first label
  double pair_rms_angle_deg = 0;     ///< feature net: both normals after the best matching
  double surface_rms_angle_deg = 0;  ///< pair feature net: the likelier face against the surface GT
  double membership_accuracy = 0;    ///< pair feature net: the likelier face is the point's own
  /// The same angle for the patch's own PCA normal, (0, 0, 1) in its frame: what the net must beat.
  double pca_rms_angle_deg = 0;
  size_t count = 0;
};

/// The patch dataset a config trains on (its manifest, task, height maps and validation meshes).
PatchDatasetParams dataset_params(const TrainConfig& config);

/// Runs `model` over data's validation patches in batches of batch_size, as the trainer does
/// after each epoch. A classifier's precision and recall are taken at `threshold` when it is
/// positive, else at the threshold chosen on these patches. The model is left in training mode.
ValidationResult validate_model(Model& model, const TrainConfig& config, const PatchDataset& data, int batch_size,
                                double threshold = 0);

}  // namespace dfnf
