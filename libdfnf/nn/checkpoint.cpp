#include "nn/checkpoint.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

namespace dfnf {

namespace {

constexpr int kMetricColumns = 15;
constexpr int64_t kFormatVersion = 1;

torch::Tensor history_tensor(const std::vector<EpochMetrics>& h) {
  torch::Tensor t = torch::zeros({static_cast<int64_t>(h.size()), kMetricColumns}, torch::kFloat64);
  auto a = t.accessor<double, 2>();
  for (size_t i = 0; i < h.size(); ++i) {
    const double row[kMetricColumns] = {double(h[i].epoch), h[i].lr, h[i].train_loss, h[i].val_loss, h[i].precision,
                                        h[i].recall, h[i].rms_angle_deg, h[i].samples_per_s, h[i].loader_share, h[i].seconds,
                                        h[i].pair_rms_angle_deg, h[i].surface_rms_angle_deg, h[i].membership_accuracy,
                                        h[i].threshold, h[i].pca_rms_angle_deg};
    for (int c = 0; c < kMetricColumns; ++c) a[i][c] = row[c];
  }
  return t;
}

std::vector<EpochMetrics> history_from(const torch::Tensor& t) {
  std::vector<EpochMetrics> h(static_cast<size_t>(t.size(0)));
  auto a = t.accessor<double, 2>();
  const int64_t columns = t.size(1);  // older checkpoints have fewer columns: the rest stay 0
  auto at = [&](size_t i, int64_t c) { return c < columns ? a[i][c] : 0.0; };
  for (size_t i = 0; i < h.size(); ++i)
    h[i] = {static_cast<int>(at(i, 0)), at(i, 1), at(i, 2), at(i, 3), at(i, 4), at(i, 5), at(i, 6), at(i, 7), at(i, 8),
            at(i, 9), at(i, 10), at(i, 11), at(i, 12), at(i, 13), at(i, 14)};
  return h;
}

void save_atomically(torch::serialize::OutputArchive& archive, const std::string& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    try {
      archive.save_to(out);
    } catch (const std::exception& e) {
      throw Error(path + ": cannot write checkpoint: " + e.what());
    }
  });
}

void load_archive(torch::serialize::InputArchive& archive, const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": checkpoint not found");
  try {
    archive.load_from(path);
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable dfnf checkpoint (" + std::string(e.what()).substr(0, 200) + ")");
  }
}

void write_model(torch::serialize::OutputArchive& archive, Model& model, const std::string& config_yaml) {
  torch::serialize::OutputArchive model_archive;
  model.module().save(model_archive);
  archive.write("model", model_archive);
  archive.write("config", c10::IValue(config_yaml));
  archive.write("kind", c10::IValue(model_kind_name(model.kind())));
  archive.write("format_version", c10::IValue(kFormatVersion));
}

std::string read_model(torch::serialize::InputArchive& archive, Model& model, const std::string& path) {
  c10::IValue kind, config;
  try {
    archive.read("kind", kind);
    archive.read("config", config);
  } catch (const std::exception&) {
    throw Error(path + ": not a dfnf checkpoint (no 'kind' or 'config' entry)");
  }
  if (kind.toStringRef() != model_kind_name(model.kind()))
    throw Error(path + ": holds a " + kind.toStringRef() + " model, not a " + model_kind_name(model.kind()));
  try {
    torch::serialize::InputArchive model_archive;
    archive.read("model", model_archive);
    model.module().load(model_archive);
  } catch (const std::exception& e) {
    throw Error(path + ": the weights do not fit this network (stem, width or input size differ?): " +
                std::string(e.what()).substr(0, 200));
  }
  return config.toStringRef();
}

}  // namespace

void save_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer& optimizer, const TrainState& state,
                     const std::string& config_yaml) {
  torch::serialize::OutputArchive archive;
  write_model(archive, model, config_yaml);
  torch::serialize::OutputArchive optimizer_archive;
  optimizer.save(optimizer_archive);
  archive.write("optimizer", optimizer_archive);
  archive.write("epoch", c10::IValue(static_cast<int64_t>(state.epoch)));
  archive.write("step_in_epoch", c10::IValue(static_cast<int64_t>(state.step_in_epoch)));
  archive.write("global_step", c10::IValue(static_cast<int64_t>(state.global_step)));
  archive.write("best_val_loss", c10::IValue(state.best_val_loss));
  archive.write("has_best", c10::IValue(state.has_best));
  archive.write("seconds", c10::IValue(state.seconds));
  archive.write("history", history_tensor(state.history));
  archive.write("torch_rng", at::detail::getDefaultCPUGenerator().get_state());
  save_atomically(archive, path);
}

void load_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer& optimizer, TrainState& state,
                     std::string& config_yaml) {
  torch::serialize::InputArchive archive;
  load_archive(archive, path);
  config_yaml = read_model(archive, model, path);
  try {
    torch::serialize::InputArchive optimizer_archive;
    archive.read("optimizer", optimizer_archive);
    optimizer.load(optimizer_archive);
    c10::IValue v;
    archive.read("epoch", v);
    state.epoch = static_cast<int>(v.toInt());
    archive.read("step_in_epoch", v);
    state.step_in_epoch = static_cast<int>(v.toInt());
    archive.read("global_step", v);
    state.global_step = v.toInt();
    archive.read("best_val_loss", v);
    state.best_val_loss = v.toDouble();
    archive.read("has_best", v);
    state.has_best = v.toBool();
    archive.read("seconds", v);
    state.seconds = v.toDouble();
    torch::Tensor history, rng;
    archive.read("history", history);
    state.history = history_from(history);
    archive.read("torch_rng", rng);
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    generator.set_state(rng);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": checkpoint is incomplete (" + std::string(e.what()).substr(0, 200) + ")");
  }
}

void save_weights(const std::string& path, Model& model, const std::string& config_yaml, double threshold) {
  torch::serialize::OutputArchive archive;
  write_model(archive, model, config_yaml);
  if (threshold > 0) archive.write("threshold", c10::IValue(threshold));
  save_atomically(archive, path);
}

double load_threshold(const std::string& path) {
  torch::serialize::InputArchive archive;
  load_archive(archive, path);
  c10::IValue v;
  return archive.try_read("threshold", v) ? v.toDouble() : 0.0;
}

std::string load_weights(const std::string& path, Model& model) {
  torch::serialize::InputArchive archive;
  load_archive(archive, path);
  return read_model(archive, model, path);
}

std::string metrics_csv(const std::vector<EpochMetrics>& history) {
  std::string csv =
      "epoch,lr,train_loss,val_loss,precision,recall,rms_angle_deg,samples_per_s,loader_share,seconds,pair_rms_angle_deg,"
      "surface_rms_angle_deg,membership_accuracy,threshold,pca_rms_angle_deg\n";
  for (const auto& m : history)
    csv += fmt::format("{},{:.6g},{:.6g},{:.6g},{:.4f},{:.4f},{:.3f},{:.1f},{:.3f},{:.1f},{:.3f},{:.3f},{:.4f},{:.2f},{:.3f}\n", m.epoch,
                       m.lr, m.train_loss, m.val_loss, m.precision, m.recall, m.rms_angle_deg, m.samples_per_s,
                       m.loader_share, m.seconds, m.pair_rms_angle_deg, m.surface_rms_angle_deg, m.membership_accuracy,
                       m.threshold, m.pca_rms_angle_deg);
  return csv;
}

}  // namespace dfnf
