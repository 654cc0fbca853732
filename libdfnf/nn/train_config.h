#pragma once
/// \file
/// Parameters of one training run. A YAML file in configs/ mirrors this struct section by
/// section (model, height_map, data, augment, optimizer, run) and names the models it trains:
///
///     models: [classifier, feature, nonfeature]
///     run: {epochs: 100, output: build/runs/paper}   # shared by all three
///     feature: {run: {epochs: 300}}                  # per-model overrides, same sections
///
/// Each model's run.output is `<run.output>/<model>`. A missing key keeps the default below;
/// an unknown or ill-typed key is an error naming the file, key and line.
#include <cstdint>
#include <string>
#include <vector>

#include "nn/model.h"
#include "patch/height_map.h"

namespace dfnf {

struct TrainDataParams {
  std::string manifest = "build/datasets/train/manifest.tsv";
  size_t patches_per_mesh = 2000;  ///< per mesh per epoch (paper: 2K)
  /// > 0: an epoch is this many patches, each from a uniformly drawn training mesh, whatever
  /// the number of meshes (for datasets of hundreds of procedural shapes). 0: patches_per_mesh
  /// per training mesh.
  size_t patches_per_epoch = 0;
  /// Whole training meshes held out for validation (all their noise levels). When empty, a
  /// fixed `validation_fraction` of each cloud's points is held out instead.
  std::vector<std::string> validation_meshes{"dragknob", "cow"};
  double validation_fraction = 0.1;
  size_t validation_patches_per_mesh = 500;
  /// Meshes whose name starts with this are not trained on, though validation may use them
  /// ("cad" leaves out the procedural shapes; "": none).
  std::string exclude_prefix;
  /// > 0: each training cloud also trains as a copy with its noise scaled by this, for the
  /// nearly clean patches that the filter's later passes give the nets (data/patch_dataset.h). 0: none.
  double residual_noise_scale = 0;
  /// With copies: the share of each mesh's training patches that come from them, in (0, 1].
  double residual_noise_share = 0.5;
  /// Which meshes get copies: "all", or "with_features" (those with feature points in the manifest).
  bool residual_noise_featured_only = false;
};

/// How the feature net's targets are posed.
enum class FeatureTarget {
  Ordered,  ///< the paper: (dominant, secondary) in that order, l2 (6 outputs)
  Pair,     ///< the unordered pair and p's face membership (nn/losses.h, pair_normal_loss; 7 outputs)
};

/// "ordered" or "pair", the names the YAML uses.
std::string feature_target_name(FeatureTarget target);

/// The classifier's loss: the paper's weighted l2 on the softmax, or the weighted
/// cross-entropy (nn/losses.h); both weigh a sample by g(θ).
enum class ClassifierLoss { L2, CrossEntropy };

/// "l2" or "cross_entropy", the names the YAML uses.
std::string classifier_loss_name(ClassifierLoss loss);

struct LossParams {
  FeatureTarget feature_target = FeatureTarget::Ordered;
  ClassifierLoss classifier = ClassifierLoss::L2;
  double membership_weight = 0.25;  ///< weight of the membership BCE in the pair loss
  bool sign_invariant = true;       ///< pair loss: each normal's distance ignores its sign
};

struct AugmentParams {
  bool swap_axes = true;   ///< μ1 ↔ μ2 (transposes the map)
  bool flip_axes = true;   ///< μ1 → −μ1, μ2 → −μ2, μ3 → −μ3 (mirrors, and negated heights)
};

struct OptimizerParams {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double weight_decay = 0;
  double lr_decay = 0.9;       ///< multiply the lr by this ...
  int lr_decay_every = 100;    ///< ... every this many epochs
};

struct RunParams {
  std::string output = "build/runs/default";  ///< per model: <output>/<model>/ holds checkpoints, metrics.csv, loss.png
  int epochs = 100;
  int batch_size = 64;   ///< the global batch; with W ranks each takes batch_size / W
  uint64_t seed = 1;
  int threads = 0;       ///< torch and loader threads, 0 = all cores
  /// 0: each batch's height maps are made in the training thread, on all `threads`, between
  /// steps. k > 0: a background loader makes the next batch on k threads while torch trains
  /// on the remaining threads − k, hiding the loader when the net alone is cheap (LeNet).
  int loader_threads = 0;
  int max_steps = 0;     ///< stop after this many steps in total (0 = no limit); for tests and studies
  double max_minutes = 0;  ///< stop (with a checkpoint) after this wall-clock time (0 = no limit)
};

struct TrainConfig {
  ModelKind kind = ModelKind::Classifier;
  ResNetOptions resnet;     ///< normal nets, and a ResNet classifier; outputs follow the kind
  ClassifierNet classifier_net = ClassifierNet::LeNet;  ///< YAML model.classifier_net
  HeightMapParams height_map;
  TrainDataParams data;
  AugmentParams augment;
  LossParams loss;
  OptimizerParams optimizer;
  RunParams run;

  /// The network's input side: 32 for a LeNet classifier, resnet.input_size otherwise.
  int input_size() const;
  int outputs() const;
};

/// One config per model the file lists, in its order. Throws dfnf::Error naming the file, key
/// and line of a bad or unknown key.
std::vector<TrainConfig> load_train_configs(const std::string& path);
/// The same from YAML text (`origin` names it in messages).
std::vector<TrainConfig> parse_train_configs(const std::string& yaml, const std::string& origin);
/// One model's resolved config as YAML (with run.output already per model), which
/// parse_train_configs() reads back to the same single config.
std::string train_config_to_yaml(const TrainConfig& config);

}  // namespace dfnf
