// dfnf-info: what this machine gives dfnf: thread counts, the live BLAS, the mesh cache; and
// the manifest of a shipped model folder (io/model_manifest.h).
//
//   dfnf-info [--threads N]
//   dfnf-info --write-manifest models/default --config configs/cpu.yaml --split datasets/splits/train.txt
//             --levels 0.005,0.01,0.015,0.02 --procedural 300 --procedural-smooth 100 --commit $(git rev-parse --short HEAD)
//   dfnf-info --check models/default
//   dfnf-info --cloud scan.ply        the cloud's size, spacing and noise, as dfnf-infer sees them
#include <CLI/CLI.hpp>

#include <cstdio>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "data/dataset_config.h"
#include "geometry/average_spacing.h"
#include "geometry/surface_noise.h"
#include "io/model_manifest.h"
#include "infer/model_set.h"
#include "io/point_cloud_io.h"
#include "nn/train_config.h"
#include "nn/torch_runtime.h"

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  if (dfnf::refuse_low_address_space("dfnf-info")) return dfnf::kExitError;
  CLI::App app{"dfnf-info: the runtime dfnf sees"};
  int threads = 0;
  app.add_option("-j,--threads", threads, "threads, 0 = all cores")->capture_default_str()->check(dfnf::non_negative());
  std::string write_dir, check_dir, cloud_path, config, split, commit = "unknown";
  std::vector<double> levels;
  app.add_option("--write-manifest", write_dir, "write DIR/manifest.json for a trained model folder");
  app.add_option("--check", check_dir, "verify DIR/manifest.json and load the models");
  app.add_option("--cloud", cloud_path, "print a cloud's point count, extent, spacing r_avg and noise σ̂");
  app.add_option("--config", config, "the training config (for --write-manifest)");
  app.add_option("--split", split, "the training split list (for --write-manifest)");
  app.add_option("--levels", levels, "the training noise levels (for --write-manifest)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0));
  int procedural_cad = 0, procedural_smooth = 0;
  app.add_option("--procedural", procedural_cad, "procedural CAD-like shapes trained on beside the split (for --write-manifest)")
      ->check(dfnf::non_negative());
  app.add_option("--procedural-smooth", procedural_smooth, "procedural smooth shapes trained on (for --write-manifest)")
      ->check(dfnf::non_negative());
  app.add_option("--commit", commit, "the commit that trained the models (for --write-manifest)");
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  dfnf::exit_on_interrupt();
  threads = dfnf::cap_threads(threads);
  return dfnf::run_main("dfnf-info", [&] {
    if (!write_dir.empty()) {
      if (config.empty() || split.empty() || levels.empty())
        throw dfnf::Error("--write-manifest needs --config, --split and --levels");
      dfnf::check_outputs({{(std::filesystem::path(write_dir) / "manifest.json").string(), "--write-manifest", {"json"}}},
                          {{config, "--config"}, {split, "--split"}});
      dfnf::ModelManifest m = dfnf::describe_model_folder(write_dir);
      m.config = config;
      m.commit = commit;
      m.training_meshes = dfnf::read_split(split);
      m.noise_levels = levels;
      m.procedural_cad = procedural_cad;
      m.procedural_smooth = procedural_smooth;
      m.validation_meshes = dfnf::load_train_configs(config).front().data.validation_meshes;
      dfnf::write_model_manifest(write_dir, m);
      std::printf("wrote %s/manifest.json (%zu files)\n", write_dir.c_str(), m.files.size());
      return dfnf::kExitOk;
    }
    if (!check_dir.empty()) {
      if (!dfnf::verify_model_folder(check_dir)) throw dfnf::Error(check_dir + "/manifest.json: missing");
      dfnf::load_model_set(check_dir);
      std::printf("%s: every checksum matches and the three models load\n", check_dir.c_str());
      return dfnf::kExitOk;
    }
    if (!cloud_path.empty()) {
      const dfnf::PointCloud cloud = dfnf::read_point_cloud(cloud_path);
      Eigen::AlignedBox3d box;
      for (const dfnf::Vec3& p : cloud.points) box.extend(p);
      const double spacing = dfnf::compute_average_spacing(cloud.points, {6, threads});
      dfnf::SurfaceNoiseParams noise_params;
      noise_params.threads = threads;
      const double noise = dfnf::estimate_surface_noise(cloud.points, noise_params);
      std::printf("%s\npoints: %zu\ndiagonal: %.6g\nspacing (r_avg): %.6g\nnoise (sigma): %.6g = %.3f r_avg = %.4f %% of the diagonal\n",
                  cloud_path.c_str(), cloud.points.size(), box.diagonal().norm(), spacing, noise, noise / spacing,
                  100 * noise / box.diagonal().norm());
      return dfnf::kExitOk;
    }
    const dfnf::TorchRuntimeInfo info = dfnf::configure_torch_runtime(threads);
    const std::string meshes = dfnf::default_meshes_dir();
    std::size_t count = 0;
    if (std::filesystem::is_directory(meshes))
      for (const auto& entry : std::filesystem::directory_iterator(meshes)) count += entry.path().extension() == ".off";
    std::printf("cores: %d\ntorch threads: %d\nBLAS: %s\nmeshes: %s (%zu .off files%s)\n", dfnf::resolve_threads(0),
                info.threads, info.blas.c_str(), meshes.c_str(), count,
                count ? "" : "; run datasets/get_meshes.sh");
    if (info.reference_blas) spdlog::error("the live BLAS is the slow reference implementation (install libopenblas0-openmp: see docs/platform.md)");
    return info.reference_blas ? dfnf::kExitError : dfnf::kExitOk;
  });
}
