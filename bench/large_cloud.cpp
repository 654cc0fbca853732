// dfnf-infer's work on a large cloud whose noise fits its density: N area samples of a CAD mesh
// with Gaussian noise chosen so that σ / r_avg equals that of a 20,000-point cloud at 1 % of
// the diagonal (the training clouds' ratio), filtered with the default settings.
//
// It reports the wall time, the peak RSS and the seconds per stage, next to the floor: the
// networks alone on the maps this run gave them, at the maps/s that each network reaches on
// random maps of its input size, batched as the run batches them (bench/network_throughput's
// measure). total ÷ floor is what the rest of the pipeline costs on top of the networks.
//
// Targets on 2 cores: 1,000,000 points in ≤ 10 min wall and ≤ 4 GiB peak RSS, total ÷ floor ≤ 1.5.
//
//   build/bench/large_cloud [--points 1000000] [--mesh PATH] [--model models/default] [-j 2]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <cstdio>

#include "bench_util.h"
#include "core/error.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "data/dataset_config.h"
#include "geometry/average_spacing.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "io/point_cloud_io.h"
#include "nn/torch_runtime.h"

using namespace dfnf;

namespace {

// Maps per second of `loaded`'s forward pass on random maps, in batches of `batch`, over
// about `budget` seconds after one warm-up batch.
double maps_per_second(LoadedModel& loaded, int64_t batch, double budget) {
  torch::NoGradGuard no_grad;
  const int s = loaded.model->input_size();
  const torch::Tensor x = torch::randn({batch, 1, s, s}) * 0.1;
  (void)loaded.model->forward(x);
  const auto start = std::chrono::steady_clock::now();
  int calls = 0;
  do {
    (void)loaded.model->forward(x);
    ++calls;
  } while (bench::seconds_since(start) < budget);
  return static_cast<double>(calls * batch) / bench::seconds_since(start);
}

// The noise σ that gives the `clean` samples σ / r_avg = `ratio` once added, r_avg being that
// of the noisy cloud (fixed-point steps from the clean cloud's spacing).
double noise_for_ratio(const Points& clean, double ratio) {
  double sigma = ratio * compute_average_spacing(clean);
  for (int step = 0; step < 3; ++step) sigma = ratio * compute_average_spacing(add_gaussian_noise(clean, sigma, 2));
  return sigma;
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"dfnf inference on a large cloud with noise that fits its density: time, memory and the network floor"};
  std::string mesh_path = default_meshes_dir() + "/anchor.off", model_dir = "models/default";
  size_t points = 1000000, reference_points = 20000;
  double reference_level = 0.01, rate_seconds = 3;
  InferenceParams params;
  app.add_option("--mesh", mesh_path)->capture_default_str();
  app.add_option("--model", model_dir)->capture_default_str();
  app.add_option("--points", points)->capture_default_str();
  app.add_option("--reference-points", reference_points, "the cloud whose σ / r_avg is matched")->capture_default_str();
  app.add_option("--reference-level", reference_level, "its noise, × the diagonal")->capture_default_str();
  app.add_option("--rate-seconds", rate_seconds, "time per network for the floor's maps/s")->capture_default_str();
  app.add_option("-j,--threads", params.threads)->capture_default_str();
  std::string write_path;
  app.add_option("--write", write_path, "write the noisy cloud here (.ply, .xyz) and stop, to run dfnf-infer on it");
  CLI11_PARSE(app, argc, argv);
  try {
    configure_torch_runtime(params.threads);
    ModelSet models = load_model_set(model_dir);
    const TriangleMesh mesh = read_mesh(mesh_path);
    const double diagonal = bounding_box_diagonal(mesh.vertices);
    const Points reference = add_gaussian_noise(sample_mesh_by_area(mesh, {reference_points, 1}).points,
                                                reference_level * diagonal, 2);
    const double ratio = reference_level * diagonal / compute_average_spacing(reference);
    const Points clean = sample_mesh_by_area(mesh, {points, 1}).points;
    const double sigma = noise_for_ratio(clean, ratio);
    Points cloud = add_gaussian_noise(clean, sigma, 2);
    std::printf("%s, %zu points: sigma %.4g (%.4g %% of the diagonal), sigma / r_avg %.3f as at %zu points and %.3g %%\n",
                mesh_path.c_str(), cloud.size(), sigma, 100 * sigma / diagonal, ratio, reference_points,
                100 * reference_level);
    std::fflush(stdout);
    if (!write_path.empty()) {
      PointCloud out;
      out.points = std::move(cloud);
      write_point_cloud(write_path, out);
      std::printf("wrote %s\n", write_path.c_str());
      return 0;
    }
    const double before = process_status_mib("VmHWM");
    StageTimes times;
    const auto start = std::chrono::steady_clock::now();
    const PassResult last = filter_point_cloud(
        cloud, models, params,
        [&](int iteration, const Points&, const PassResult& pass) {
          std::printf("  pass %d done at %.0f s: moved %.3g (RMS)%s%s\n", iteration, bench::seconds_since(start), pass.moved,
                      pass.stopped.empty() ? "" : "; stopped: ", pass.stopped.c_str());
          std::fflush(stdout);
        },
        &times);
    const double elapsed = bench::seconds_since(start);
    const double peak = process_status_mib("VmHWM");
    const int64_t batch = static_cast<int64_t>(params.batch_size);
    const double floor = times.classifier.maps / maps_per_second(models.classifier, batch, rate_seconds) +
                         times.feature.maps / maps_per_second(models.feature, batch, rate_seconds) +
                         times.nonfeature.maps / maps_per_second(models.nonfeature, batch, rate_seconds);
    const double forward = times.classifier.seconds + times.feature.seconds + times.nonfeature.seconds;
    std::printf("%d threads: %.1f s wall; r_avg+tree %.1f, classify %.1f, perturb %.1f, normals %.1f (voting %.1f), update %.1f\n",
                resolve_threads(params.threads), elapsed, times.spacing, times.classify, times.perturb, times.normals,
                times.voting, times.update);
    std::printf("maps: classifier %zu, feature %zu, non-feature %zu; forward passes %.1f s in the run\n",
                times.classifier.maps, times.feature.maps, times.nonfeature.maps, forward);
    std::printf("floor %.1f s (those maps at the networks' own maps/s); total / floor %.2f\n", floor, elapsed / floor);
    std::printf("peak RSS %.0f MiB (%.0f MiB with the models and the cloud, before inference); %s\n", peak, before,
                last.stopped.c_str());
    return 0;
  } catch (const Error& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
