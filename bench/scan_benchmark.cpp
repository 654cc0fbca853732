// Real scans without ground truth, the clean scan as its own reference (metrics/scan_reference.h):
//   - harm: each filter run on the clean scan; RMS distance to the scan's surface ÷ spacing;
//   - noise removed: Gaussian noise of LEVEL × the bounding-box diagonal added, then filtered;
//     RMS distance ÷ spacing and Chamfer (× 1e5, D = 1) against the clean scan.
// Side by side in one run: the input itself, jet smoothing, CGAL bilateral smoothing,
// PCA+update and dfnf with its defaults. Prints one Markdown row per (scan, level, method).
// The classical filters run with configs/baselines.yaml, tuned on 20,000-point training clouds
// (scripts/tune_baselines.sh), and a scan nearer in point count (on a log scale) to one of
// --sparse-baselines (tuned by DFNF_POINTS=N scripts/tune_baselines.sh) gets that profile's rows
// as well, marked [2k], [5k]: which suits a sparse scan depends on its noise as well as its
// density, so both are shown.
//
//   build/bench/scan_benchmark [--scans a.xyz,b.ply] [--levels 0,0.005,0.01] [--model models/default]
//                              [--fixed-passes 6] [--configs a.yaml,b.yaml] [--filters jet-smooth,...]
//                              [--sparse-baselines 2000=configs/baselines-pts2000.yaml,...|none]
// --configs: one dfnf row per inference config (configs/infer.yaml's keys), named by its file
// stem, in place of the defaults' row; --filters none: no classical rows.
// Scans default to libcgal-demo's kitten.xyz, oni.ply, hippo1.ply, hippo2.ply, ball.ply,
// poste_france.xyz, radar.xyz, building.ply and point_set_3.xyz (datasets/get_meshes.sh puts them
// under $DFNF_CACHE/data/points_3), then two synthetic scans of smooth shapes with fine relief
// (ground_truth/relief_shapes.h), bumpy-sphere and engraved-plate: 30,000 area samples, kept
// where one of four viewpoints sees them (ground_truth/virtual_scan.h), without noise. Log
// lines go to stderr.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "baselines/baseline_config.h"
#include "baselines/normal_baselines.h"
#include "baselines/position_baselines.h"
#include "core/error.h"
#include "core/runtime.h"
#include "core/triangle_mesh.h"
#include "data/dataset_config.h"
#include "ground_truth/relief_shapes.h"
#include "ground_truth/virtual_scan.h"
#include "infer/inference_config.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "io/point_cloud_io.h"
#include "metrics/scan_reference.h"
#include "metrics/surface_distance.h"
#include "noise/gaussian_noise.h"
#include "nn/torch_runtime.h"

using namespace dfnf;

namespace {

// A synthetic scan of a relief shape by name, without noise; no value for any other name.
std::optional<Points> relief_scan(const std::string& name) {
  TriangleMesh mesh;
  if (name == "bumpy-sphere") mesh = make_bumpy_sphere();
  else if (name == "engraved-plate") mesh = make_engraved_plate();
  else return std::nullopt;
  VirtualScanParams scan;
  scan.samples = 30000;
  scan.viewpoints = 4;
  scan.range_noise = 0;
  return virtual_scan(mesh, scan).clean;
}

// A baseline profile: the filters' parameters tuned on clouds of `points` points.
struct BaselineProfile {
  std::size_t points = 0;
  std::string label;  // "" for the 20,000-point profile, else "[5k]" and the like
  BaselineConfig config;
};

// "N=FILE" -> the profile of FILE for N points; an error names the entry.
BaselineProfile parse_sparse_profile(const std::string& entry, int threads) {
  const std::size_t eq = entry.find('=');
  const std::string count = entry.substr(0, eq);
  const bool digits = eq != std::string::npos && !count.empty() && count.size() < 10 &&
                      count.find_first_not_of("0123456789") == std::string::npos;
  const std::size_t points = digits ? std::stoul(count) : 0;
  if (points == 0) throw Error("--sparse-baselines: '" + entry + "' is not POINTS=FILE with POINTS > 0");
  BaselineProfile profile{points, "", load_baseline_config(entry.substr(eq + 1))};
  profile.label = points % 1000 == 0 ? "[" + std::to_string(points / 1000) + "k]" : "[" + std::to_string(points) + "]";
  profile.config.filters.threads = threads;
  return profile;
}

// The profile whose point count is nearest `points` on a log scale (ties: the denser).
const BaselineProfile& profile_for(const std::vector<BaselineProfile>& profiles, std::size_t points) {
  const BaselineProfile* best = &profiles.front();
  for (const BaselineProfile& p : profiles) {
    const double distance = std::abs(std::log(double(p.points) / double(points)));
    const double best_distance = std::abs(std::log(double(best->points) / double(points)));
    if (distance < best_distance || (distance == best_distance && p.points > best->points)) best = &p;
  }
  return *best;
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"filters on real scans, the clean scan as its own reference"};
  const std::string points_dir = std::filesystem::path(default_meshes_dir()).parent_path().string() + "/points_3";
  std::vector<std::string> scans{"kitten.xyz",       "oni.ply",   "hippo1.ply",   "hippo2.ply",     "ball.ply",
                                 "poste_france.xyz", "radar.xyz", "building.ply", "point_set_3.xyz",
                                 "bumpy-sphere",     "engraved-plate"};
  std::vector<double> levels{0, 0.005, 0.01};
  std::vector<std::string> filters{"jet-smooth", "bilateral", "pca+update"};
  std::string model_dir = "models/default", baselines_path = "configs/baselines.yaml";
  std::vector<std::string> configs;
  std::vector<std::string> sparse_baselines{"2000=configs/baselines-pts2000.yaml", "5000=configs/baselines-pts5000.yaml"};
  int reference_k = 20, threads = 0, fixed_passes = 0;
  app.add_option("--scans", scans, "scan files (a bare name is looked up in " + points_dir + "), or bumpy-sphere, engraved-plate")->delimiter(',');
  app.add_option("--levels", levels, "noise levels, × the bounding-box diagonal (0 = the clean scan)")->delimiter(',');
  app.add_option("--filters", filters, "classical filters (none: no classical rows)")->delimiter(',');
  app.add_option("--configs", configs, "inference configs, one dfnf row each (default: the defaults)")->delimiter(',');
  app.add_option("--model", model_dir)->capture_default_str();
  app.add_option("--baselines", baselines_path, "the classical filters for clouds of about 20,000 points")
      ->capture_default_str();
  app.add_option("--sparse-baselines", sparse_baselines,
                 "POINTS=FILE profiles for sparser scans, nearest point count wins (none: --baselines alone)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--reference-k", reference_k, "neighbours of the clean scan's PCA normals")->capture_default_str();
  app.add_option("--fixed-passes", fixed_passes, "also dfnf with exactly this many passes, not adaptive (0 = not)")
      ->capture_default_str();
  app.add_option("-j,--threads", threads)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_mt("scan_benchmark"));  // stdout holds the table alone
  try {
    configure_torch_runtime(threads);
    ModelSet models = load_model_set(model_dir);
    std::vector<BaselineProfile> profiles{{20000, "", load_baseline_config(baselines_path)}};
    profiles.front().config.filters.threads = threads;
    if (sparse_baselines != std::vector<std::string>{"none"})
      for (const std::string& entry : sparse_baselines) profiles.push_back(parse_sparse_profile(entry, threads));
    std::vector<std::pair<std::string, InferenceParams>> runs;
    for (const std::string& config : configs)
      runs.emplace_back("dfnf " + std::filesystem::path(config).stem().string(), load_inference_config(config));
    if (runs.empty()) runs.emplace_back("dfnf", InferenceParams{});
    for (auto& run : runs) run.second.threads = threads;
    if (filters == std::vector<std::string>{"none"}) filters.clear();
    std::printf("| scan | points | level | method | RMS distance / spacing | Chamfer (1e-5) | seconds |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const std::string& scan : scans) {
      const std::optional<Points> synthetic = relief_scan(scan);
      const std::string path = std::filesystem::path(scan).has_parent_path() ? scan : points_dir + "/" + scan;
      const Points clean = synthetic ? *synthetic : read_point_cloud(path).points;
      PcaNormalParams pca;
      pca.k = reference_k;
      const ScanReference reference(clean, pca_normals(clean, pca, threads));
      const double diagonal = bounding_box_diagonal(clean);
      const std::string name = std::filesystem::path(path).stem().string();
      std::vector<const BaselineProfile*> scan_profiles{&profiles.front()};
      if (const BaselineProfile& nearest = profile_for(profiles, clean.size()); &nearest != &profiles.front())
        scan_profiles.push_back(&nearest);
      if (!filters.empty())
        spdlog::info("{}: {} points, the classical filters as tuned for {} points", name, clean.size(),
                     scan_profiles.back()->points);
      for (double level : levels) {
        const Points input = level > 0 ? add_gaussian_noise(clean, level * diagonal, 1) : clean;
        auto row = [&](const std::string& method, const Points& result, double seconds) {
          std::printf("| %s | %zu | %g | %s | %.3f | %.3f | %.1f |\n", name.c_str(), clean.size(), level, method.c_str(),
                      reference.rms_distance(result, threads) / reference.spacing(),
                      chamfer_e5(result, clean, diagonal, threads), seconds);
          std::fflush(stdout);
        };
        row("input", input, 0);
        for (const BaselineProfile* profile : scan_profiles)
          for (const std::string& filter : filters) {
            const auto start = std::chrono::steady_clock::now();
            const FilteredCloud out = run_position_baseline(filter, input, profile->config.filters);
            row(profile->label.empty() ? filter : filter + " " + profile->label, out.points,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          }
        auto run_dfnf = [&](const std::string& method, const InferenceParams& params) {
          Points filtered = input;
          double input_spacing = 0;
          int passes = 0;
          const auto start = std::chrono::steady_clock::now();
          const PassResult last = filter_point_cloud(filtered, models, params, [&](int iteration, const Points&, const PassResult& pass) {
            if (iteration == 1) input_spacing = pass.r_avg;
            passes = iteration;
          });
          row(method, filtered, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          if (params.adaptive && params.move_points)
            spdlog::info("{} at {}, {}: noise {:.3f} × r_avg, {} pass(es); {}", name, level, method,
                         input_spacing > 0 ? last.noise / input_spacing : 0.0, passes, last.stopped);
        };
        for (const auto& [method, params] : runs) run_dfnf(method, params);
        if (fixed_passes > 0) {
          InferenceParams fixed = runs.front().second;
          fixed.adaptive = false;
          fixed.iterations = fixed_passes;
          run_dfnf("dfnf (" + std::to_string(fixed_passes) + " passes)", fixed);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan_benchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
