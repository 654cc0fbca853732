#include "nn/train_config.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/config_node.h"
#include "core/error.h"
#include "io/input_file.h"

namespace dfnf {

int TrainConfig::input_size() const {
  return kind == ModelKind::Classifier && classifier_net == ClassifierNet::LeNet ? 32 : resnet.input_size;
}
int TrainConfig::outputs() const {
  if (kind == ModelKind::Classifier) return 2;
  if (kind == ModelKind::NonFeatureNormals) return 3;
  return loss.feature_target == FeatureTarget::Pair ? 7 : 6;
}

std::string feature_target_name(FeatureTarget target) { return target == FeatureTarget::Pair ? "pair" : "ordered"; }

std::string classifier_loss_name(ClassifierLoss loss) { return loss == ClassifierLoss::CrossEntropy ? "cross_entropy" : "l2"; }

namespace {

// data.residual_noise_meshes: which meshes get residual-noise copies.
const char* copied_meshes_name(bool featured_only) { return featured_only ? "with_features" : "all"; }

TrainConfig parse_one(const ConfigNode& root, ModelKind kind, bool output_is_final) {
  TrainConfig c;
  c.kind = kind;
  const ConfigNode model = root.section("model");
  model.read("stem", c.resnet.stem);
  model.read("width", c.resnet.width);
  model.read("input_size", c.resnet.input_size);
  std::string classifier_net = classifier_net_name(c.classifier_net);
  model.read("classifier_net", classifier_net);
  c.classifier_net = parse_classifier_net(classifier_net, model.where("classifier_net"));

  const ConfigNode hm = root.section("height_map");
  hm.read("radius_scale", c.height_map.radius_scale);
  std::string frame_center = frame_center_name(c.height_map.frame_center);
  hm.read("frame_center", frame_center);
  c.height_map.frame_center = parse_frame_center(frame_center, hm.where("frame_center"));

  const ConfigNode data = root.section("data");
  data.read("manifest", c.data.manifest);
  data.read("patches_per_mesh", c.data.patches_per_mesh);
  data.read("patches_per_epoch", c.data.patches_per_epoch);
  data.read("validation_meshes", c.data.validation_meshes);
  data.read("validation_fraction", c.data.validation_fraction);
  data.read("validation_patches_per_mesh", c.data.validation_patches_per_mesh);
  data.read("exclude_prefix", c.data.exclude_prefix);
  data.read("residual_noise_scale", c.data.residual_noise_scale);
  if (c.data.residual_noise_scale < 0 || c.data.residual_noise_scale >= 1)
    throw Error(data.where("residual_noise_scale") + " must be in [0, 1), not " + std::to_string(c.data.residual_noise_scale));
  data.read("residual_noise_share", c.data.residual_noise_share);
  if (!(c.data.residual_noise_share > 0 && c.data.residual_noise_share <= 1))
    throw Error(data.where("residual_noise_share") + " must be in (0, 1], not " + std::to_string(c.data.residual_noise_share));
  std::string copied_meshes = copied_meshes_name(c.data.residual_noise_featured_only);
  data.read("residual_noise_meshes", copied_meshes);
  if (copied_meshes != "all" && copied_meshes != "with_features")
    throw Error(data.where("residual_noise_meshes") + " must be all or with_features, not '" + copied_meshes + "'");
  c.data.residual_noise_featured_only = copied_meshes == "with_features";

  const ConfigNode aug = root.section("augment");
  aug.read("swap_axes", c.augment.swap_axes);
  aug.read("flip_axes", c.augment.flip_axes);

  const ConfigNode loss = root.section("loss");
  std::string target = feature_target_name(c.loss.feature_target);
  loss.read("feature_target", target);
  if (target == "pair") c.loss.feature_target = FeatureTarget::Pair;
  else if (target == "ordered") c.loss.feature_target = FeatureTarget::Ordered;
  else throw Error(loss.where("feature_target") + " must be 'pair' or 'ordered', not '" + target + "'");
  std::string classifier_loss = classifier_loss_name(c.loss.classifier);
  loss.read("classifier", classifier_loss);
  if (classifier_loss == "cross_entropy") c.loss.classifier = ClassifierLoss::CrossEntropy;
  else if (classifier_loss == "l2") c.loss.classifier = ClassifierLoss::L2;
  else throw Error(loss.where("classifier") + " must be 'l2' or 'cross_entropy', not '" + classifier_loss + "'");
  loss.read("membership_weight", c.loss.membership_weight);
  loss.read("sign_invariant", c.loss.sign_invariant);
  if (!(c.loss.membership_weight >= 0)) throw Error(loss.where("membership_weight") + " must be 0 or positive");

  const ConfigNode opt = root.section("optimizer");
  opt.read("lr", c.optimizer.lr);
  opt.read("beta1", c.optimizer.beta1);
  opt.read("beta2", c.optimizer.beta2);
  opt.read("weight_decay", c.optimizer.weight_decay);
  opt.read("lr_decay", c.optimizer.lr_decay);
  opt.read("lr_decay_every", c.optimizer.lr_decay_every);

  const ConfigNode run = root.section("run");
  run.read("output", c.run.output);
  run.read("epochs", c.run.epochs);
  run.read("batch_size", c.run.batch_size);
  run.read("seed", c.run.seed);
  run.read("threads", c.run.threads);
  run.read("loader_threads", c.run.loader_threads);
  run.read("max_steps", c.run.max_steps);
  run.read("max_minutes", c.run.max_minutes);
  if (!output_is_final) c.run.output += "/" + model_kind_name(kind);

  c.resnet.outputs = c.outputs();
  if (c.kind != ModelKind::Classifier || c.classifier_net == ClassifierNet::ResNet) {
    try {
      validate(c.resnet);
    } catch (const Error& e) {
      throw Error(root.origin() + ": model (" + model_kind_name(kind) + "): " + e.what());
    }
  }
  auto positive = [&](const ConfigNode& node, const char* key, double value) {
    if (!(value > 0)) throw Error(node.where(key) + " must be positive");
  };
  positive(hm, "radius_scale", c.height_map.radius_scale);
  positive(data, "patches_per_mesh", static_cast<double>(c.data.patches_per_mesh));
  positive(opt, "lr", c.optimizer.lr);
  positive(opt, "lr_decay", c.optimizer.lr_decay);
  positive(opt, "lr_decay_every", c.optimizer.lr_decay_every);
  positive(run, "epochs", c.run.epochs);
  positive(run, "batch_size", c.run.batch_size);
  if (!(c.data.validation_fraction >= 0 && c.data.validation_fraction < 1))
    throw Error(data.where("validation_fraction") + " must be in [0, 1)");
  if (c.run.threads < 0) throw Error(run.where("threads") + " must be 0 (all cores) or positive");
  if (c.run.loader_threads < 0) throw Error(run.where("loader_threads") + " must be 0 (no background loader) or positive");
  if (c.run.max_steps < 0) throw Error(run.where("max_steps") + " must be 0 (no limit) or positive");
  if (!(c.run.max_minutes >= 0)) throw Error(run.where("max_minutes") + " must be 0 (no limit) or positive");
  if (!(c.optimizer.beta1 >= 0 && c.optimizer.beta1 < 1)) throw Error(opt.where("beta1") + " must be in [0, 1)");
  if (!(c.optimizer.beta2 >= 0 && c.optimizer.beta2 < 1)) throw Error(opt.where("beta2") + " must be in [0, 1)");
  if (!(c.optimizer.weight_decay >= 0)) throw Error(opt.where("weight_decay") + " must be 0 or positive");
  return c;
}

}  // namespace

std::vector<TrainConfig> parse_train_configs(const std::string& yaml, const std::string& origin) {
  const ConfigNode root = ConfigNode::parse(yaml, origin);
  std::vector<std::string> names{"classifier"};
  root.read("models", names);
  bool output_is_final = false;  // set by train_config_to_yaml for a single resolved model
  root.read("output_is_final", output_is_final);
  if (names.empty()) throw Error(root.where("models") + " must name at least one of classifier, feature, nonfeature");
  std::vector<TrainConfig> configs;
  for (const std::string& name : names) {
    ModelKind kind;
    try {
      kind = parse_model_kind(name);
    } catch (const Error& e) {
      throw Error(root.where("models") + ": " + e.what());
    }
    configs.push_back(parse_one(root.section(name).over(root), kind, output_is_final));
  }
  root.finish();
  return configs;
}

std::vector<TrainConfig> load_train_configs(const std::string& path) {
  return parse_train_configs(read_text_file(path, "config file"), path);
}

std::string train_config_to_yaml(const TrainConfig& c) {
  std::string val;
  for (const auto& m : c.data.validation_meshes) val += fmt::format("{}\"{}\"", val.empty() ? "" : ", ", m);
  return fmt::format(
      "models: [{}]\noutput_is_final: true\nmodel:\n  stem: {}\n  width: {}\n  input_size: {}\n  classifier_net: {}\n"
      "height_map:\n  radius_scale: {}\n  frame_center: {}\n"
      "data:\n  manifest: \"{}\"\n  patches_per_mesh: {}\n  patches_per_epoch: {}\n  validation_meshes: [{}]\n  validation_fraction: {}\n"
      "  validation_patches_per_mesh: {}\n  exclude_prefix: \"{}\"\n  residual_noise_scale: {}\n  residual_noise_share: {}\n"
      "  residual_noise_meshes: {}\n"
      "augment:\n  swap_axes: {}\n  flip_axes: {}\n"
      "loss:\n  feature_target: {}\n  classifier: {}\n  membership_weight: {}\n  sign_invariant: {}\n"
      "optimizer:\n  lr: {}\n  beta1: {}\n  beta2: {}\n  weight_decay: {}\n  lr_decay: {}\n  lr_decay_every: {}\n"
      "run:\n  output: \"{}\"\n  epochs: {}\n  batch_size: {}\n  seed: {}\n  threads: {}\n  loader_threads: {}\n  max_steps: {}\n"
      "  max_minutes: {}\n",
      model_kind_name(c.kind), c.resnet.stem, c.resnet.width, c.resnet.input_size, classifier_net_name(c.classifier_net),
      c.height_map.radius_scale,
      frame_center_name(c.height_map.frame_center),
      c.data.manifest, c.data.patches_per_mesh, c.data.patches_per_epoch, val, c.data.validation_fraction, c.data.validation_patches_per_mesh, c.data.exclude_prefix,
      c.data.residual_noise_scale, c.data.residual_noise_share, copied_meshes_name(c.data.residual_noise_featured_only),
      c.augment.swap_axes, c.augment.flip_axes, feature_target_name(c.loss.feature_target), classifier_loss_name(c.loss.classifier),
      c.loss.membership_weight, c.loss.sign_invariant,
      c.optimizer.lr, c.optimizer.beta1, c.optimizer.beta2,
      c.optimizer.weight_decay, c.optimizer.lr_decay, c.optimizer.lr_decay_every, c.run.output, c.run.epochs,
      c.run.batch_size, c.run.seed, c.run.threads, c.run.loader_threads, c.run.max_steps, c.run.max_minutes);
}

}  // namespace dfnf
