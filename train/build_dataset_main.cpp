// dfnf-dataset: builds a labeled dataset from a split of meshes (see libdfnf/data/build_dataset.h).
//
//   dfnf-dataset --config configs/dataset.yaml [--split FILE] [--output DIR] [--meshes DIR]
//                [--num-points N] [--levels 0.005,0.01] [--threads N] [--procedural N]
//                [--procedural-smooth N]
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "data/build_dataset.h"

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  CLI::App app{"dfnf-dataset: clean samples, noisy clouds and per-point labels from meshes"};
  std::string config_path = "configs/dataset.yaml", split, output, meshes;
  long num_points = -1;
  int threads = -1;
  std::vector<double> levels;
  app.add_option("-c,--config", config_path, "YAML config")->capture_default_str();
  app.add_option("--split", split, "split list (overrides dataset.split)");
  app.add_option("-o,--output", output, "output folder (overrides dataset.output)");
  app.add_option("--meshes", meshes, "folder of NAME.off meshes (overrides dataset.meshes_dir)");
  app.add_option("-n,--num-points", num_points, "samples per mesh (overrides sampling.num_points)")
      ->check(CLI::Range(16L, 1000000000L));
  app.add_option("--levels", levels, "noise levels as fractions of the diagonal")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("-j,--threads", threads, "threads, 0 = all cores (overrides dataset.threads)")->check(dfnf::non_negative());
  long procedural = -1;
  app.add_option("--procedural", procedural, "procedural CAD-like shapes to add (overrides procedural.count)")
      ->check(CLI::Range(0L, 1000000L));
  long procedural_smooth = -1;
  app.add_option("--procedural-smooth", procedural_smooth,
                 "procedural smooth shapes with thin parts to add (overrides procedural.smooth_count)")
      ->check(CLI::Range(0L, 1000000L));
  int scan_viewpoints = -1;
  app.add_option("--scan-viewpoints", scan_viewpoints,
                 "a virtual scan from this many viewpoints, 0 = plain area samples (overrides sampling.scan_viewpoints)")
      ->check(CLI::Range(0, 1000));
  bool no_rotate = false;
  app.add_flag("--no-rotate", no_rotate, "keep each mesh's own orientation (overrides dataset.rotate)");
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  dfnf::exit_on_interrupt();
  threads = dfnf::cap_threads(threads);
  return dfnf::run_main("building the dataset", [&] {
    dfnf::DatasetConfig config = dfnf::load_dataset_config(config_path);
    if (!split.empty()) config.split = split;
    if (!output.empty()) config.output = output;
    if (!meshes.empty()) config.meshes_dir = meshes;
    if (num_points >= 0) config.ground_truth.sampling.num_points = static_cast<size_t>(num_points);
    if (!levels.empty()) config.noise_levels = levels;
    if (threads >= 0) config.ground_truth.threads = threads;
    if (no_rotate) config.ground_truth.rotate = false;
    if (procedural >= 0) config.procedural.count = static_cast<size_t>(procedural);
    if (procedural_smooth >= 0) config.procedural.smooth_count = static_cast<size_t>(procedural_smooth);
    if (scan_viewpoints >= 0) config.ground_truth.scan.viewpoints = scan_viewpoints;
    config.ground_truth.threads = dfnf::cap_threads(config.ground_truth.threads);
    std::vector<dfnf::InputPath> inputs{{config_path, "--config"},
                                        {config.meshes_dir.empty() ? dfnf::default_meshes_dir() : config.meshes_dir, "--meshes"}};
    if (!config.split.empty()) inputs.push_back({config.split, "--split"});
    // check_outputs() creates a missing output folder; a failed run removes it again if it is empty.
    const bool output_existed = std::filesystem::exists(config.output);
    dfnf::check_outputs({{config.output, "--output", {}, /*folder=*/true}}, inputs);
    spdlog::info("dfnf-dataset: split {} -> {}", config.split, config.output);

    const auto start = std::chrono::steady_clock::now();
    std::vector<dfnf::ManifestEntry> entries;
    try {
      entries = dfnf::build_dataset(config, [&](const dfnf::ManifestEntry& e, size_t done, size_t total) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        spdlog::info("[{}/{}] {:<22} level {:<6} r_avg {:.4g}  feature {:5.1f} %  balance {:4.1f} %  ({:.1f} s)", done,
                     total, e.mesh, e.level, e.r_avg, 100.0 * e.feature / e.points, 100.0 * e.balance / e.points, s);
      });
    } catch (...) {
      std::error_code ec;
      if (!output_existed) std::filesystem::remove(config.output, ec);  // only if empty: removes no file
      throw;
    }
    std::printf("\n%-22s %7s %8s %10s %9s %9s %8s  %s\n", "mesh", "level", "points", "r_avg", "feature", "balance",
                "|Psi|", "noisy cloud");
    for (const auto& e : entries)
      std::printf("%-22s %7.4g %8zu %10.4g %9zu %9zu %8zu  %s/%s\n", e.mesh.c_str(), e.level, e.points, e.r_avg,
                  e.feature, e.balance, e.sharp, config.output.c_str(), e.noisy.c_str());
    std::printf("\nwrote %zu noisy clouds, their clean samples and %s/manifest.tsv\n", entries.size(),
                config.output.c_str());
    return dfnf::kExitOk;
  });
}
