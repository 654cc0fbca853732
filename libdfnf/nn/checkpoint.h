#pragma once
/// \file
/// One-file training checkpoints (torch::serialize archives): the model, the optimizer, where
/// training stands (epoch, step within it), the metrics so far, torch's RNG state and the
/// resolved config. Written atomically: a temporary file, then a rename.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "nn/model.h"

namespace dfnf {

struct EpochMetrics {
  int epoch = 0;              ///< 1-based: the epoch just finished
  double lr = 0;
  double train_loss = 0;
  double val_loss = 0;
  double precision = 0, recall = 0;  ///< classifier: feature class at ϖ > threshold
  double rms_angle_deg = 0;           ///< normal nets: the first normal, unoriented
  double samples_per_s = 0;
  double loader_share = 0;            ///< fraction of step time spent making height maps
  double seconds = 0;                 ///< wall-clock since the run began (cumulative over resumes)
  double pair_rms_angle_deg = 0;      ///< feature net: both normals after the best matching
  double surface_rms_angle_deg = 0;   ///< pair feature net: the likelier face against the surface GT
  double membership_accuracy = 0;     ///< pair feature net
  double threshold = 0;               ///< classifier: chosen on validation
  double pca_rms_angle_deg = 0;       ///< normal nets: the patch's own PCA normal, for comparison
};

struct TrainState {
  int epoch = 0;          ///< epochs completed
  int step_in_epoch = 0;  ///< steps of epoch `epoch` already taken (after an interrupt)
  long global_step = 0;
  double best_val_loss = 0;
  bool has_best = false;
  double seconds = 0;     ///< wall-clock spent training so far
  std::vector<EpochMetrics> history;
};

void save_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer& optimizer, const TrainState& state,
                     const std::string& config_yaml);
/// Throws dfnf::Error naming the file if it cannot be read or does not match the model.
void load_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer& optimizer, TrainState& state,
                     std::string& config_yaml);

/// Model weights plus the config that made them (the shipped form, without optimizer state),
/// and for a classifier the feature threshold chosen on validation (0: none).
void save_weights(const std::string& path, Model& model, const std::string& config_yaml, double threshold = 0);
/// The threshold save_weights() stored, or 0 when the file has none.
double load_threshold(const std::string& path);
/// Loads weights saved by save_weights() or save_checkpoint(). Returns the stored config YAML.
std::string load_weights(const std::string& path, Model& model);

/// The metrics as CSV text (a header line, then one row per epoch).
std::string metrics_csv(const std::vector<EpochMetrics>& history);

}  // namespace dfnf
