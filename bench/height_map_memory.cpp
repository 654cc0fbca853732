// Peak memory while making the height map of every point of a large cloud (default 1,000,000
// points), streamed in batches. Memory must be bounded by the batch size, not by N: run it at
// two sizes and compare the growth above the cloud itself.
//
//   build/bench/height_map_memory [--points 1000000] [--batch 4096]
#include <CLI/CLI.hpp>
#include <cstdio>

#include "bench_util.h"
#include "core/error.h"
#include "core/runtime.h"
#include "data/dataset_config.h"
#include "geometry/average_spacing.h"
#include "geometry/kd_tree.h"
#include "patch/height_map.h"

using namespace dfnf;

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"height-map peak memory"};
  std::string mesh_path = default_meshes_dir() + "/fandisk.off";
  size_t points = 1000000, batch = 4096;
  app.add_option("--mesh", mesh_path);
  app.add_option("--points", points);
  app.add_option("--batch", batch);
  CLI11_PARSE(app, argc, argv);
  try {
    const Points cloud = bench::make_noisy_cloud(mesh_path, points, 0.01);
    const KdTree tree(cloud);
    const double r_avg = compute_average_spacing(cloud, tree);
    const double before = process_status_mib("VmHWM");
    const HeightMapGenerator generator(cloud, tree, r_avg);
    std::vector<float> maps(batch * 48 * 48);
    std::vector<Mat3> frames(batch);
    double checksum = 0;
    const auto start = std::chrono::steady_clock::now();
    for (size_t b = 0; b < cloud.size(); b += batch) {
      const size_t count = std::min(batch, cloud.size() - b);
      std::vector<Index> indices(count);
      for (size_t k = 0; k < count; ++k) indices[k] = static_cast<Index>(b + k);
      generator.compute_into(indices.data(), count, maps.data(), frames.data(), nullptr);
      checksum += maps[count / 2 * 48 * 48 + 1200];  // consume the batch, as a network would
    }
    const double elapsed = bench::seconds_since(start);
    const double after = process_status_mib("VmHWM");
    const double all_maps_mib = cloud.size() * 48.0 * 48 * 4 / (1 << 20);
    std::printf("points %zu, batch %zu: peak RSS %.0f MiB with the cloud and kd-tree, %.0f MiB after all maps "
                "(+%.0f MiB; storing every map would take %.0f MiB); %.1f s, %.0f maps/s (checksum %.3g)\n",
                cloud.size(), batch, before, after, after - before, all_maps_mib, elapsed, cloud.size() / elapsed, checksum);
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
