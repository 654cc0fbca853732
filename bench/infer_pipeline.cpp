// Wall time and peak memory of dfnf inference on one noisy cloud, as dfnf-infer runs it:
// classify, perturb, normals, two-plane refinement and the position update, κ passes.
// Targets (issue 4): 20,000 points with κ = 6 in ≤ 60 s on 2 cores; 1,000,000 points with peak
// RSS ≤ 4 GiB.
//
//   build/bench/infer_pipeline [--points 20000] [--iterations 6] [--model models/default] [--mesh PATH]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "bench_util.h"
#include "core/error.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "data/dataset_config.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "nn/torch_runtime.h"

using namespace dfnf;

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"dfnf inference: wall time and peak RSS"};
  std::string mesh_path = default_meshes_dir() + "/fandisk.off", model_dir = "models/default";
  size_t points = 20000;
  InferenceParams params;
  app.add_option("--mesh", mesh_path)->capture_default_str();
  app.add_option("--model", model_dir)->capture_default_str();
  app.add_option("--points", points)->capture_default_str();
  app.add_option("--iterations", params.iterations)->capture_default_str();
  app.add_option("-j,--threads", params.threads)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    configure_torch_runtime(params.threads);
    ModelSet models = load_model_set(model_dir);
    Points cloud = bench::make_noisy_cloud(mesh_path, points, 0.01);
    const double before = bench::proc_status_mib("VmHWM");
    StageTimes times;
    const auto start = std::chrono::steady_clock::now();
    filter_point_cloud(cloud, models, params, {}, &times);
    const double elapsed = bench::seconds_since(start);
    std::printf("points %zu, kappa %d, %d threads: %.1f s wall (r_avg+tree %.1f, classify %.1f, perturb %.1f, normals %.1f, "
                "update %.1f); peak RSS %.0f MiB (%.0f MiB with the models and the cloud, before inference)\n",
                cloud.size(), params.iterations, resolve_threads(params.threads), elapsed, times.spacing, times.classify,
                times.perturb, times.normals, times.update, bench::proc_status_mib("VmHWM"), before);
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
