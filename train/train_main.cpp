// dfnf-train: trains the classifier and the two normal nets from a YAML config.
//
//   dfnf-train --config configs/cpu.yaml [--models classifier,feature] [--resume]
//              [--output DIR] [--epochs N] [--max-steps N] [--threads N]
//
// Data-parallel across processes or machines when WORLD_SIZE > 1 (MASTER_ADDR, MASTER_PORT,
// RANK, WORLD_SIZE, as with torchrun; see scripts/train_distributed.sh). Ctrl-C saves a
// checkpoint and exits; --resume continues from it.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <csignal>

#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "nn/torch_runtime.h"
#include "train/distributed.h"
#include "train/trainer.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends at once
  std::signal(SIGTERM, SIG_DFL);
}
}  // namespace

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  if (dfnf::refuse_low_address_space("dfnf-train")) return dfnf::kExitError;
  CLI::App app{"dfnf-train: train the dfnf networks from a YAML config"};
  std::string config_path = "configs/cpu.yaml", output;
  std::vector<std::string> models;
  bool resume = false;
  int epochs = 0, max_steps = -1, threads = -1;
  app.add_option("-c,--config", config_path, "YAML config")->capture_default_str();
  app.add_option("--models", models, "train only these of the config's models")->delimiter(',');
  app.add_flag("--resume", resume, "continue from OUTPUT/MODEL/checkpoint.pt where present");
  app.add_option("-o,--output", output, "run folder (overrides run.output)");
  app.add_option("--epochs", epochs, "epochs (overrides run.epochs)")->check(dfnf::positive());
  app.add_option("--max-steps", max_steps, "stop after this many steps per model (overrides run.max_steps), 0 = no limit")
      ->check(dfnf::non_negative());
  app.add_option("-j,--threads", threads, "threads, 0 = all cores (overrides run.threads)")->check(dfnf::non_negative());
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  return dfnf::run_main("training", [&] {
    std::vector<dfnf::TrainConfig> configs;
    std::vector<dfnf::TrainConfig> loaded = dfnf::load_train_configs(config_path);
    // A misspelt --models name would otherwise train nothing and exit 0.
    std::string known;
    for (const dfnf::TrainConfig& config : loaded) known += (known.empty() ? "" : ", ") + dfnf::model_kind_name(config.kind);
    for (const std::string& name : models) {
      bool found = false;
      for (const dfnf::TrainConfig& config : loaded) found = found || dfnf::model_kind_name(config.kind) == name;
      if (!found)
        throw dfnf::Error("--models: '" + name + "' is not a model of " + config_path + " (it trains " + known + ")");
    }
    for (dfnf::TrainConfig& config : loaded) {
      const std::string kind = dfnf::model_kind_name(config.kind);
      if (!models.empty() && std::find(models.begin(), models.end(), kind) == models.end()) continue;
      if (!output.empty()) config.run.output = output + "/" + kind;
      if (epochs > 0) config.run.epochs = epochs;
      if (max_steps >= 0) config.run.max_steps = max_steps;
      if (threads >= 0) config.run.threads = threads;
      config.run.threads = dfnf::cap_threads(config.run.threads);
      configs.push_back(config);
    }
    // The run folder may hold the checkpoint that --resume reads, so it lists what it writes.
    std::vector<dfnf::OutputPath> outputs;
    std::vector<dfnf::InputPath> inputs{{config_path, "--config"}};
    for (const dfnf::TrainConfig& config : configs) {
      outputs.push_back({config.run.output, "run.output", {}, /*folder=*/true, /*holds_no_inputs=*/false});
      for (const char* name : {"config.yaml", "checkpoint.pt", "best.pt", "metrics.csv", "loss.png"})
        outputs.push_back({config.run.output + "/" + name, "run.output", {}});
      inputs.push_back({config.data.manifest, "data.manifest"});
    }
    dfnf::check_outputs(outputs, inputs);
    const auto distributed = dfnf::Distributed::from_environment();
    if (!distributed->is_main()) spdlog::set_level(spdlog::level::warn);
    for (dfnf::TrainConfig& config : configs) {
      const std::string kind = dfnf::model_kind_name(config.kind);
      dfnf::configure_torch_runtime(config.run.threads);
      dfnf::TrainOptions options;
      options.resume = resume;
      options.distributed = distributed.get();
      options.stop = &g_stop;
      const dfnf::TrainResult result = dfnf::train_model(config, options);
      if (result.interrupted && g_stop) {
        spdlog::info("interrupted; rerun with --resume to continue");
        return dfnf::kExitInterrupted;
      }
      if (!distributed->is_main()) continue;
      if (result.finished)
        spdlog::info("{}: done, {} epochs; best weights in {}/best.pt", kind, result.state.epoch, config.run.output);
      else
        spdlog::info("{}: stopped at epoch {}, step {}; rerun with --resume to continue", kind, result.state.epoch + 1,
                     result.state.step_in_epoch);
    }
    return dfnf::kExitOk;
  });
}
