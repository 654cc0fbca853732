// How well σ̂ (geometry/surface_noise.h) reads the noise of a dataset's clouds: per cloud of a
// manifest, the σ that dfnf-dataset added (per axis), r_avg, and σ̂ from the k-nearest quadric
// fit alone and after the cylinder refinements, each also as a ratio to σ. With --scales, per
// cloud σ ÷ r_avg, then σ̂ ÷ σ refined at each k given, one scale alone, and last the shipped
// two-scale σ̂ ÷ σ.
//
//   build/analysis/noise_estimate --manifest build/tuning/cad/manifest.tsv [--meshes anchor,mpi] [--levels 0.005,0.02]
//   build/analysis/noise_estimate --manifest build/tuning/cad/manifest.tsv --scales 8,20
//   build/analysis/noise_estimate --clouds kitten.xyz --noise 0.005 --k 8,20
// (--noise: Gaussian noise of that × the bounding-box diagonal added first, seed 1 as
// bench/scan_benchmark adds it; the table then gives σ ÷ r_avg, σ̂ ÷ σ per k and two-scale.)
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "data/manifest.h"
#include "geometry/average_spacing.h"
#include "geometry/surface_noise.h"
#include "io/point_cloud_io.h"
#include "noise/gaussian_noise.h"

using namespace dfnf;

namespace {

// σ̂ of `points` from fits over k neighbours, at that one scale (no fine one).
double one_scale_noise(const Points& points, int k) {
  SurfaceNoiseParams params;
  params.k = k;
  params.fine_k = 0;
  return estimate_surface_noise(points, params);
}

// The separator row of a Markdown table of `columns` columns.
std::string separator(size_t columns) {
  std::string row = "|";
  for (size_t i = 0; i < columns; ++i) row += "---|";
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"how well the surface noise estimate reads a dataset's noise"};
  std::string manifest_path;
  std::vector<std::string> meshes;
  std::vector<double> levels;
  std::vector<std::string> clouds;
  std::vector<int> ks;
  app.add_option("--manifest", manifest_path);
  app.add_option("--clouds", clouds, "plain clouds instead: σ̂ ÷ r_avg of each, for every --k")->delimiter(',');
  app.add_option("--k", ks, "with --clouds: the fits' neighbour counts (default 20)")->delimiter(',');
  app.add_option("--meshes", meshes, "only these meshes (default: all)")->delimiter(',');
  app.add_option("--levels", levels, "only these noise levels (default: all)")->delimiter(',');
  std::vector<int> scales;
  app.add_option("--scales", scales, "with --manifest: σ̂ ÷ σ refined at each of these k alone (no fine scale)")->delimiter(',');
  double noise = 0;
  app.add_option("--noise", noise, "with --clouds: add Gaussian noise of this × the bounding-box diagonal first")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  try {
    if (!clouds.empty()) {
      if (ks.empty()) ks = {20};
      std::printf("| cloud | points | r_avg |%s", noise > 0 ? " σ ÷ r_avg |" : "");
      for (int k : ks) std::printf(noise > 0 ? " σ̂ ÷ σ, k = %d |" : " σ̂ ÷ r_avg, k = %d |", k);
      std::printf("%s\n%s\n", noise > 0 ? " σ̂ ÷ σ, two scales |" : "", separator(3 + ks.size() + (noise > 0 ? 2 : 0)).c_str());
      for (const std::string& path : clouds) {
        const Points clean = read_point_cloud(path).points;
        const double sigma = noise * bounding_box_diagonal(clean);
        const Points points = noise > 0 ? add_gaussian_noise(clean, sigma, 1) : clean;
        const double r_avg = compute_average_spacing(points);
        std::printf("| %s | %zu | %.4g |", path.c_str(), points.size(), r_avg);
        if (noise > 0) std::printf(" %.3f |", sigma / r_avg);
        for (int k : ks) std::printf(" %.3f |", one_scale_noise(points, k) / (noise > 0 ? sigma : r_avg));
        if (noise > 0) std::printf(" %.3f |", estimate_surface_noise(points) / sigma);
        std::printf("\n");
        std::fflush(stdout);
      }
      return 0;
    }
    if (manifest_path.empty()) throw Error("noise_estimate: --manifest or --clouds is needed");
    const std::filesystem::path folder = std::filesystem::path(manifest_path).parent_path();
    if (scales.empty()) {
      std::printf("| mesh | level | σ | r_avg | σ̂, k nearest | ratio | σ̂, refined | ratio |\n%s\n", separator(8).c_str());
    } else {
      std::printf("| mesh | level | σ ÷ r_avg |");
      for (int k : scales) std::printf(" σ̂ ÷ σ, k = %d |", k);
      std::printf(" σ̂ ÷ σ, two scales |\n%s\n", separator(4 + scales.size()).c_str());
    }
    for (const ManifestEntry& row : read_manifest(manifest_path)) {
      if (!meshes.empty() && std::find(meshes.begin(), meshes.end(), row.mesh) == meshes.end()) continue;
      if (!levels.empty() && std::none_of(levels.begin(), levels.end(),
                                          [&](double l) { return std::abs(l - row.level) < 1e-12; }))
        continue;
      const Points points = read_point_cloud((folder / row.noisy).string()).points;
      if (!scales.empty()) {
        std::printf("| %s | %g | %.3f |", row.mesh.c_str(), row.level, row.sigma / row.r_avg);
        for (int k : scales) std::printf(" %.3f |", one_scale_noise(points, k) / row.sigma);
        std::printf(" %.3f |\n", estimate_surface_noise(points) / row.sigma);
        std::fflush(stdout);
        continue;
      }
      SurfaceNoiseParams nearest;
      nearest.refinements = 0;
      nearest.fine_k = 0;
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
