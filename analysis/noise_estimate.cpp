// How well σ̂ (geometry/surface_noise.h) reads the noise of a dataset's clouds: per cloud of a
// manifest, the σ that dfnf-dataset added (per axis), r_avg, and σ̂ from the k-nearest quadric
// fit alone and after the cylinder refinements, each also as a ratio to σ.
//
//   build/analysis/noise_estimate --manifest build/tuning/cad/manifest.tsv [--meshes anchor,mpi] [--levels 0.005,0.02]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "data/manifest.h"
#include "geometry/surface_noise.h"
#include "io/point_cloud_io.h"

using namespace dfnf;

int main(int argc, char** argv) {
  CLI::App app{"how well the surface noise estimate reads a dataset's noise"};
  std::string manifest_path;
  std::vector<std::string> meshes;
  std::vector<double> levels;
  app.add_option("--manifest", manifest_path)->required();
  app.add_option("--meshes", meshes, "only these meshes (default: all)")->delimiter(',');
  app.add_option("--levels", levels, "only these noise levels (default: all)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  try {
    const std::filesystem::path folder = std::filesystem::path(manifest_path).parent_path();
    std::printf("| mesh | level | σ | r_avg | σ̂, k nearest | ratio | σ̂, refined | ratio |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    for (const ManifestEntry& row : read_manifest(manifest_path)) {
      if (!meshes.empty() && std::find(meshes.begin(), meshes.end(), row.mesh) == meshes.end()) continue;
      if (!levels.empty() && std::none_of(levels.begin(), levels.end(),
                                          [&](double l) { return std::abs(l - row.level) < 1e-12; }))
        continue;
      const Points points = read_point_cloud((folder / row.noisy).string()).points;
      SurfaceNoiseParams nearest;
      nearest.refinements = 0;
      const double plain = estimate_surface_noise(points, nearest), refined = estimate_surface_noise(points);
      std::printf("| %s | %g | %.4g | %.4g | %.4g | %.3f | %.4g | %.3f |\n", row.mesh.c_str(), row.level, row.sigma,
                  row.r_avg, plain, plain / row.sigma, refined, refined / row.sigma);
      std::fflush(stdout);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "noise_estimate: %s\n", e.what());
    return 1;
  }
  return 0;
}
