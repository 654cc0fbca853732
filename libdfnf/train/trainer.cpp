#include "train/trainer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/threads.h"
#include "data/patch_dataset.h"
#include "nn/losses.h"
#include "train/check_resume_config.h"
#include "train/distributed.h"
#include "train/loss_plot.h"
#include "train/progress_bar.h"

namespace dfnf {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFeatureThreshold = 0.85;  // ϖ_t, paper §5: the fallback threshold
constexpr double kTargetPrecision = 0.85;   // the classifier's threshold keeps at least this precision

PatchTask task_of(ModelKind kind) {
  switch (kind) {
    case ModelKind::Classifier: return PatchTask::Classify;
    case ModelKind::FeatureNormals: return PatchTask::FeatureNormals;
    case ModelKind::NonFeatureNormals: return PatchTask::NonFeatureNormals;
  }
  return PatchTask::Classify;
}

}  // namespace

PatchDatasetParams dataset_params(const TrainConfig& c) {
  PatchDatasetParams p;
  const int loader_threads = c.run.loader_threads > 0 ? c.run.loader_threads : c.run.threads;
  p.manifest = c.data.manifest;
  p.task = task_of(c.kind);
  p.height_map = c.height_map;
  p.height_map.threads = loader_threads;
  p.input_size = c.input_size();
  p.patches_per_mesh = c.data.patches_per_mesh;
  p.patches_per_epoch = c.data.patches_per_epoch;
  p.pair_targets = c.kind == ModelKind::FeatureNormals && c.loss.feature_target == FeatureTarget::Pair;
  p.validation_meshes = c.data.validation_meshes;
  p.exclude_prefix = c.data.exclude_prefix;
  p.residual_noise_scale = c.data.residual_noise_scale;
  p.residual_noise_share = c.data.residual_noise_share;
  p.residual_noise_featured_only = c.data.residual_noise_featured_only;
  p.validation_fraction = c.data.validation_fraction;
  p.validation_patches_per_mesh = c.data.validation_patches_per_mesh;
  p.swap_axes = c.augment.swap_axes;
  p.flip_axes = c.augment.flip_axes;
  p.seed = c.run.seed;
  p.threads = loader_threads;
  return p;
}

namespace {

struct Tensors {
  torch::Tensor maps, targets, weights;
};

// Views of the batch's buffers; valid while `batch` lives.
Tensors as_tensors(PatchBatch& batch) {
  const int64_t b = static_cast<int64_t>(batch.count);
  return {torch::from_blob(batch.maps.data(), {b, 1, batch.size, batch.size}),
          torch::from_blob(batch.targets.data(), {b, batch.targets_per_sample}),
          torch::from_blob(batch.weights.data(), {b})};
}

torch::Tensor loss_of(const TrainConfig& config, const torch::Tensor& output, const Tensors& t) {
  if (config.kind == ModelKind::Classifier)
    return config.loss.classifier == ClassifierLoss::CrossEntropy ? weighted_cross_entropy_loss(output, t.targets, t.weights)
                                                                  : weighted_l2_loss(output, t.targets, t.weights);
  if (output.size(1) == 7) return pair_normal_loss(output, t.targets, config.loss.membership_weight, config.loss.sign_invariant);
  return normal_l2_loss(output, t.targets);
}

// Squared unoriented angles, per row, between B×3 unit vectors.
torch::Tensor squared_angles(const torch::Tensor& x, const torch::Tensor& y) {
  return torch::acos((x * y).sum(1).abs().clamp(0, 1)).pow(2);
}

torch::Tensor unit_rows(const torch::Tensor& x) {
  return torch::nn::functional::normalize(x, torch::nn::functional::NormalizeFuncOptions().dim(1));
}

// The classifier's threshold on validation: the highest recall at precision ≥ kTargetPrecision;
// when no threshold reaches that precision, the highest F1.
struct ThresholdChoice {
  double threshold = kFeatureThreshold, precision = 0, recall = 0;
};

ThresholdChoice precision_recall_at(double threshold, const std::vector<float>& scores, const std::vector<uint8_t>& actual) {
  size_t tp = 0, fp = 0, fn = 0;
  for (size_t i = 0; i < scores.size(); ++i) {
    const bool predicted = scores[i] > threshold;
    tp += predicted && actual[i];
    fp += predicted && !actual[i];
    fn += !predicted && actual[i];
  }
  return {threshold, tp + fp ? static_cast<double>(tp) / (tp + fp) : 0.0, tp + fn ? static_cast<double>(tp) / (tp + fn) : 0.0};
}

ThresholdChoice choose_threshold(const std::vector<float>& scores, const std::vector<uint8_t>& actual) {
  ThresholdChoice best, best_f1;
  bool reached = false;
  double f1_max = -1;
  for (int step = 5; step <= 99; ++step) {
    const double threshold = step / 100.0;
    const ThresholdChoice at = precision_recall_at(threshold, scores, actual);
    const double precision = at.precision, recall = at.recall;
    if (precision >= kTargetPrecision && (!reached || recall > best.recall)) {
      best = {threshold, precision, recall};
      reached = true;
    }
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
    if (f1 > f1_max) {
      f1_max = f1;
      best_f1 = {threshold, precision, recall};
    }
  }
  return reached ? best : best_f1;
}

}  // namespace

ValidationResult validate_model(Model& model, const TrainConfig& config, const PatchDataset& data, int batch_size,
                                double threshold) {
  ValidationResult r;
  const auto& refs = data.validation_patches();
  if (refs.empty()) return r;
  torch::NoGradGuard no_grad;
  model.module().eval();
  PatchBatch batch;
  double loss_sum = 0, angle2_sum = 0, pca_angle2_sum = 0, pair2_sum = 0, surface2_sum = 0;
  size_t members_right = 0;
  std::vector<float> scores;
  std::vector<uint8_t> actual;
  for (size_t begin = 0; begin < refs.size(); begin += batch_size) {
    const size_t count = std::min<size_t>(batch_size, refs.size() - begin);
    data.make_batch(refs.data() + begin, count, /*augment_keys=*/nullptr, batch);
    const Tensors t = as_tensors(batch);
    const torch::Tensor out = model.forward(t.maps);
    loss_sum += loss_of(config, out, t).item<double>() * count;
    if (model.kind() == ModelKind::Classifier) {
      const torch::Tensor score = LeNetImpl::score(out).contiguous();
      const torch::Tensor truth = (t.targets.select(1, 0) > 0.5).to(torch::kUInt8).contiguous();
      scores.insert(scores.end(), score.data_ptr<float>(), score.data_ptr<float>() + count);
      actual.insert(actual.end(), truth.data_ptr<uint8_t>(), truth.data_ptr<uint8_t>() + count);
      continue;
    }
    const torch::Tensor a = unit_rows(out.slice(1, 0, 3));
    const torch::Tensor t1 = t.targets.slice(1, 0, 3);
    angle2_sum += squared_angles(a, t1).sum().item<double>();
    // Labels live in the patch's PCA frame, so (0, 0, 1) is the PCA normal of the patch.
    const torch::Tensor pca_cos = t.targets.select(1, 2);
    if (model.kind() == ModelKind::NonFeatureNormals) {
      pca_angle2_sum += torch::acos(pca_cos.abs().clamp(0, 1)).pow(2).sum().item<double>();
      continue;
    }
    const torch::Tensor b = unit_rows(out.slice(1, 3, 6));
    const torch::Tensor t2 = t.targets.slice(1, 3, 6);
    const torch::Tensor in_order = squared_angles(a, t1) + squared_angles(b, t2) <= squared_angles(a, t2) + squared_angles(b, t1);
    pair2_sum += torch::where(in_order, squared_angles(a, t1) + squared_angles(b, t2), squared_angles(a, t2) + squared_angles(b, t1))
                     .sum()
                     .item<double>();
    if (out.size(1) == 7) {
      // The sharp normal is the likelier face; the surface GT is the member face of the target.
      const torch::Tensor m = t.targets.select(1, 6) > 0.5;
      const torch::Tensor surface = torch::where(m.unsqueeze(1), t1, t2);
      const torch::Tensor a_likelier = (out.select(1, 6) > 0).unsqueeze(1);
      const torch::Tensor sharp = torch::where(a_likelier, a, b);
      surface2_sum += squared_angles(sharp, surface).sum().item<double>();
      const torch::Tensor a_is_member = torch::where(in_order, m, ~m);
      members_right += (a_likelier.squeeze(1) == a_is_member).sum().item<int64_t>();
      pca_angle2_sum += torch::acos(surface.select(1, 2).abs().clamp(0, 1)).pow(2).sum().item<double>();
    } else {
      pca_angle2_sum += torch::acos(pca_cos.abs().clamp(0, 1)).pow(2).sum().item<double>();
    }
  }
  model.module().train();
  r.count = refs.size();
  r.loss = loss_sum / r.count;
  auto rms_deg = [&](double sum, double n) { return std::sqrt(sum / n) * 180.0 / M_PI; };
  if (model.kind() == ModelKind::Classifier) {
    const ThresholdChoice choice = threshold > 0 ? precision_recall_at(threshold, scores, actual) : choose_threshold(scores, actual);
    r.threshold = choice.threshold;
    r.precision = choice.precision;
    r.recall = choice.recall;
    return r;
  }
  r.rms_angle_deg = rms_deg(angle2_sum, r.count);
  r.pca_rms_angle_deg = rms_deg(pca_angle2_sum, r.count);
  if (model.kind() == ModelKind::FeatureNormals) {
    r.pair_rms_angle_deg = rms_deg(pair2_sum, 2.0 * r.count);
    if (model.outputs() == 7) {
      r.surface_rms_angle_deg = rms_deg(surface2_sum, r.count);
      r.membership_accuracy = static_cast<double>(members_right) / r.count;
    }
  }
  return r;
}

namespace {

void set_lr(torch::optim::Adam& adam, double lr) {
  for (auto& group : adam.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

}  // namespace

TrainResult train_model(const TrainConfig& config, const TrainOptions& options) {
  Distributed single;
  Distributed& dist = options.distributed ? *options.distributed : single;
  const int world = dist.world_size();
  if (config.run.batch_size % world != 0)
    throw Error(fmt::format("run.batch_size {} must be a multiple of WORLD_SIZE {}", config.run.batch_size, world));
  const int local_batch = config.run.batch_size / world;
  const int threads = resolve_threads(config.run.threads);
  const bool prefetch = config.run.loader_threads > 0;
  torch::set_num_threads(prefetch ? std::max(1, threads - config.run.loader_threads) : threads);
  torch::manual_seed(config.run.seed);

  const std::string dir = config.run.output;
  const std::string checkpoint_path = dir + "/checkpoint.pt";
  const std::string config_yaml = train_config_to_yaml(config);
  const std::string kind = model_kind_name(config.kind);
  const PatchDataset data(dataset_params(config));
  ResNetOptions resnet = config.resnet;
  resnet.outputs = config.outputs();
  Model model(config.kind, resnet, config.classifier_net);
  torch::optim::Adam adam(model.module().parameters(), torch::optim::AdamOptions(config.optimizer.lr)
                                                            .betas({config.optimizer.beta1, config.optimizer.beta2})
                                                            .weight_decay(config.optimizer.weight_decay));
  TrainResult result;
  TrainState& state = result.state;
  if (options.resume && std::filesystem::exists(checkpoint_path)) {
    std::string saved_yaml;
    load_checkpoint(checkpoint_path, model, adam, state, saved_yaml);
    // Read back through the parser, so that keys newer than the checkpoint take their defaults.
    const std::vector<TrainConfig> saved = parse_train_configs(saved_yaml, checkpoint_path);
    check_resume_config(saved.size() == 1 ? train_config_to_yaml(saved[0]) : saved_yaml, config_yaml, checkpoint_path);
    if (dist.is_main())
      spdlog::info("{}: resumed from {} at epoch {}, step {}", kind, checkpoint_path, state.epoch + 1, state.step_in_epoch);
  } else if (dist.is_main()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
  }
  dist.broadcast_parameters(model.module());
  if (dist.is_main()) {
    write_file_atomically(dir + "/config.yaml", [&](std::ostream& out) { out << config_yaml; });
    spdlog::info("{}: {} training meshes, {} clouds, {} validation patches; {} patches per epoch; batch {} ({} per rank, {} ranks)",
                 kind, data.training_meshes(), data.clouds(), data.validation_patches().size(),
                 data.patches_per_epoch(), config.run.batch_size, local_batch, world);
  }

  const auto run_start = Clock::now();
  const double seconds_before = state.seconds;
  auto elapsed = [&] { return seconds_before + std::chrono::duration<double>(Clock::now() - run_start).count(); };
  auto save = [&] {
    state.seconds = elapsed();
    if (!dist.is_main()) return;
    save_checkpoint(checkpoint_path, model, adam, state, config_yaml);
    result.checkpoint = checkpoint_path;
  };
  long steps_this_run = 0;
  auto should_stop = [&] {
    return (options.stop && options.stop->load()) || (config.run.max_steps > 0 && steps_this_run >= config.run.max_steps) ||
           (config.run.max_minutes > 0 && elapsed() >= config.run.max_minutes * 60);
  };
  PatchBatch batch;
  model.module().train();

  for (int epoch = state.epoch; epoch < config.run.epochs; ++epoch) {
    const double lr = config.optimizer.lr * std::pow(config.optimizer.lr_decay, epoch / config.optimizer.lr_decay_every);
    set_lr(adam, lr);
    const std::vector<PatchRef> refs = data.epoch_patches(epoch);
    const int steps = static_cast<int>(refs.size() / config.run.batch_size);
    if (steps == 0) throw Error(fmt::format("{}: an epoch has {} patches, fewer than one batch of {}", kind, refs.size(), config.run.batch_size));
    ProgressBar bar(fmt::format("{} epoch {}/{}", kind, epoch + 1, config.run.epochs), steps, options.progress && dist.is_main());
    double loss_sum = 0, loader_seconds = 0;
    const auto epoch_start = Clock::now();
    int steps_done = 0;
    // Rank r takes every world-th patch of the global batch: disjoint shards. Augmentation
    // keys are the patch's position in the whole run, whatever the split.
    auto load = [&, epoch](int step) {
      std::vector<PatchRef> local(local_batch);
      std::vector<uint64_t> keys(local_batch);
      for (int k = 0; k < local_batch; ++k) {
        const size_t position = static_cast<size_t>(step) * config.run.batch_size + k * world + dist.rank();
        local[k] = refs[position];
        keys[k] = static_cast<uint64_t>(epoch) * refs.size() + position;
      }
      PatchBatch b;
      data.make_batch(local.data(), local.size(), keys.data(), b);
      return b;
    };
    std::future<PatchBatch> next;
    if (prefetch) next = std::async(std::launch::async, load, state.step_in_epoch);
    for (int step = state.step_in_epoch; step < steps; ++step) {
      // The loader's cost is the time the step waits for its batch.
      const auto load_start = Clock::now();
      batch = prefetch ? next.get() : load(step);
      loader_seconds += std::chrono::duration<double>(Clock::now() - load_start).count();
      if (prefetch && step + 1 < steps) next = std::async(std::launch::async, load, step + 1);
      const Tensors t = as_tensors(batch);
      adam.zero_grad();
      const torch::Tensor loss = loss_of(config, model.forward(t.maps), t);
      loss.backward();
      dist.average_gradients(model.module());
      adam.step();
      const double global_loss = dist.sum(loss.item<double>()) / world;
      loss_sum += global_loss;
      ++steps_done;
      ++steps_this_run;
      ++state.global_step;
      state.step_in_epoch = step + 1;
      if (options.on_step) options.on_step(state.global_step, global_loss);
      const double epoch_seconds = std::chrono::duration<double>(Clock::now() - epoch_start).count();
      const double rate = steps_done * config.run.batch_size / epoch_seconds;
      const double remaining_steps = (steps - step - 1) + static_cast<double>(config.run.epochs - epoch - 1) * steps;
      bar.update(step + 1, rate, loss_sum / steps_done, remaining_steps * config.run.batch_size / rate);
      if (step + 1 < steps && should_stop()) {
        save();
        bar.finish(fmt::format("stopped at step {}/{}", step + 1, steps));
        if (dist.is_main())
          spdlog::info("{}: stopped at epoch {} step {}/{}; checkpoint {} (resume with --resume)", kind, epoch + 1, step + 1,
                       steps, checkpoint_path);
        result.interrupted = true;
        if (options.on_done) options.on_done(model);
        return result;
      }
    }
    // End of epoch: validate, record, save.
    EpochMetrics m;
    m.epoch = epoch + 1;
    m.lr = lr;
    m.train_loss = steps_done ? loss_sum / steps_done : 0;
    const double epoch_seconds = std::chrono::duration<double>(Clock::now() - epoch_start).count();
    m.samples_per_s = steps_done * config.run.batch_size / epoch_seconds;
    m.loader_share = loader_seconds / epoch_seconds;
    const ValidationResult v = dist.is_main() ? validate_model(model, config, data, 256) : ValidationResult{};
    m.val_loss = v.loss;
    m.precision = v.precision;
    m.recall = v.recall;
    m.rms_angle_deg = v.rms_angle_deg;
    m.pair_rms_angle_deg = v.pair_rms_angle_deg;
    m.surface_rms_angle_deg = v.surface_rms_angle_deg;
    m.membership_accuracy = v.membership_accuracy;
    m.threshold = v.threshold;
    m.pca_rms_angle_deg = v.pca_rms_angle_deg;
    state.epoch = epoch + 1;
    state.step_in_epoch = 0;
    m.seconds = elapsed();
    state.history.push_back(m);
    const bool best = v.count > 0 && (!state.has_best || v.loss < state.best_val_loss);
    if (best) {
      state.best_val_loss = v.loss;
      state.has_best = true;
    }
    save();
    if (dist.is_main()) {
      if (best) save_weights(dir + "/best.pt", model, config_yaml, config.kind == ModelKind::Classifier ? v.threshold : 0.0);
      write_file_atomically(dir + "/metrics.csv", [&](std::ostream& out) { out << metrics_csv(state.history); });
      std::string metric;
      if (config.kind == ModelKind::Classifier)
        metric = fmt::format("precision {:.3f} recall {:.3f} at threshold {:.2f}", v.precision, v.recall, v.threshold);
      else if (config.kind == ModelKind::NonFeatureNormals)
        metric = fmt::format("RMS angle {:.2f} deg (the patch's PCA normal: {:.2f})", v.rms_angle_deg, v.pca_rms_angle_deg);
      else if (model.outputs() == 7)
        metric = fmt::format("pair RMS {:.2f} deg, membership {:.3f}, sharp normal {:.2f} deg (PCA normal: {:.2f})",
                             v.pair_rms_angle_deg, v.membership_accuracy, v.surface_rms_angle_deg, v.pca_rms_angle_deg);
      else
        metric = fmt::format("pair RMS {:.2f} deg, dominant {:.2f} deg (PCA normal: {:.2f})", v.pair_rms_angle_deg,
                             v.rms_angle_deg, v.pca_rms_angle_deg);
      write_loss_plot(dir + "/loss.png", state.history, fmt::format("{}  {}", kind, metric));
      const std::string summary = fmt::format("loss {:.4g}  val {:.4g}  {}  {:.0f} samples/s  loader {:.0f} %{}", m.train_loss,
                                              m.val_loss, metric, m.samples_per_s, 100 * m.loader_share, best ? "  *best" : "");
      bar.finish(summary);
      spdlog::info("{} epoch {}/{}: {}", kind, epoch + 1, config.run.epochs, summary);
    }
    if (epoch + 1 < config.run.epochs && should_stop()) {
      result.interrupted = true;
      if (options.on_done) options.on_done(model);
      return result;
    }
  }
  result.finished = true;
  if (options.on_done) options.on_done(model);
  return result;
}

}  // namespace dfnf
