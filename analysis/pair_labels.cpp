// How often a dataset's feature pair (n1, n2) leaves out the point's own face: the share of
// feature points whose surface-GT normal is more than 5° and more than 20° from both members
// of their pair, and the median angle θ of the pair, per cloud of a manifest.
//
//   build/analysis/pair_labels --manifest build/datasets/train/manifest.tsv [--meshes dragknob,cow] [--level 0.01]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "data/manifest.h"

using namespace dfnf;

int main(int argc, char** argv) {
  CLI::App app{"how often feature pairs leave out the point's own face"};
  std::string manifest_path;
  std::vector<std::string> meshes;
  double level = -1;
  app.add_option("--manifest", manifest_path)->required();
  app.add_option("--meshes", meshes, "only these meshes (default: all)")->delimiter(',');
  app.add_option("--level", level, "only this noise level (default: all)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<ManifestEntry> rows = read_manifest(manifest_path);
    const std::filesystem::path folder = std::filesystem::path(manifest_path).parent_path();
    std::printf("| mesh | level | feature points | own face > 5° from the pair | > 20° | median θ (deg) |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (const ManifestEntry& row : rows) {
      if (!meshes.empty() && std::find(meshes.begin(), meshes.end(), row.mesh) == meshes.end()) continue;
      if (level >= 0 && std::abs(row.level - level) > 1e-12) continue;
      Points noisy;
      PointLabels labels;
      read_labeled_cloud((folder / row.noisy).string(), noisy, labels);
      size_t count = 0, beyond5 = 0, beyond20 = 0;
      std::vector<double> theta;
      for (size_t i = 0; i < labels.size(); ++i) {
        if (!labels.feature[i]) continue;
        const Vec3& own = labels.normal[i];
        const double c = std::max(std::abs(own.dot(labels.n1[i])), std::abs(own.dot(labels.n2[i])));
        const double angle = std::acos(std::min(1.0, c)) * 180 / M_PI;
        ++count;
        beyond5 += angle > 5;
        beyond20 += angle > 20;
        theta.push_back(labels.theta[i] * 180 / M_PI);
      }
      if (count == 0) continue;
      std::nth_element(theta.begin(), theta.begin() + theta.size() / 2, theta.end());
      std::printf("| %s | %g | %zu | %.1f %% | %.1f %% | %.0f |\n", row.mesh.c_str(), row.level, count,
                  100.0 * beyond5 / count, 100.0 * beyond20 / count, theta[theta.size() / 2]);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pair_labels: %s\n", e.what());
    return 1;
  }
  return 0;
}
