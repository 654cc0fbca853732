// Height maps per second for a 20,000-point cloud at 1 % noise (issue target: >= 20,000 maps/s
// on 2 threads). The cloud is fandisk from libcgal-demo, sampled by area.
//
//   build/bench/height_map_throughput [--mesh PATH] [--points 20000] [--level 0.01] [--repeats 5]
#include <CLI/CLI.hpp>
#include <cstdio>

#include "bench_util.h"
#include "core/error.h"
#include "core/runtime.h"
#include "data/dataset_config.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "patch/height_map.h"
#include "patch/resize_maps.h"

using namespace dfnf;

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"height-map throughput"};
  std::string mesh_path = default_meshes_dir() + "/fandisk.off";
  size_t points = 20000;
  double level = 0.01;
  int repeats = 5;
  size_t batch = 1024;
  app.add_option("--mesh", mesh_path);
  app.add_option("--points", points);
  app.add_option("--level", level);
  app.add_option("--repeats", repeats);
  app.add_option("--batch", batch);
  CLI11_PARSE(app, argc, argv);
  try {
    const Points cloud = bench::make_noisy_cloud(mesh_path, points, level);
    const KdTree tree(cloud);
    const double r_avg = compute_average_spacing(cloud, tree);
    std::printf("cloud: %zu points of %s, noise %.2f %% of the diagonal, r_avg %.4g\n", cloud.size(), mesh_path.c_str(),
                100 * level, r_avg);
    std::vector<Index> all(cloud.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<Index>(i);
    for (int threads : {1, 2}) {
      HeightMapParams params;
      params.threads = threads;
      const HeightMapGenerator generator(cloud, tree, r_avg, params);
      std::vector<float> maps(batch * 48 * 48), small(batch * 32 * 32);
      std::vector<Mat3> frames(batch);
      double best = 1e30, best_resize = 1e30;
      for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        double resize_time = 0;
        for (size_t b = 0; b < all.size(); b += batch) {
          const size_t count = std::min(batch, all.size() - b);
          generator.compute_into(all.data() + b, count, maps.data(), frames.data(), nullptr);
          const auto t = std::chrono::steady_clock::now();
          resize_maps(maps.data(), count, 48, 32, small.data());
          resize_time += bench::seconds_since(t);
        }
        best = std::min(best, bench::seconds_since(start) - resize_time);
        best_resize = std::min(best_resize, resize_time);
      }
      std::printf("threads %d: %8.0f height maps/s (48x48, best of %d), 32x32 resize %8.0f maps/s (1 thread)\n", threads,
                  cloud.size() / best, repeats, cloud.size() / best_resize);
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
