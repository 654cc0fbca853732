// The feature net's validation figures broken down by mesh and noise level: what the single
// figure in metrics.csv averages over. For each (mesh, level) of the manifest it makes the same
// validation patches the trainer makes (validation_patches_per_mesh of them, drawn from that
// mesh's feature points at that level) and prints one Markdown row.
//
//   build/bench/feature_validation --model build/runs/cpu/feature/best.pt
//                              [--meshes dragknob,cow,cad1-0000] [--patches 500] [--manifest M]
// Meshes default to the model's own validation meshes, the manifest (--manifest) to its own.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/runtime.h"
#include "infer/model_set.h"
#include "nn/torch_runtime.h"
#include "train/trainer.h"

using namespace dfnf;

namespace {

struct Row {
  std::string mesh, level;
};

// Writes a manifest next to `manifest` holding the header lines, the (mesh, level) row and the
// first row of another mesh (the dataset needs one training mesh). Returns its path.
std::string write_subset_manifest(const std::string& manifest, const Row& row, const std::string& path) {
  std::ifstream in(manifest);
  if (!in) throw Error("cannot read manifest " + manifest);
  std::ofstream out(path);
  std::string line, other;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out << line << '\n';
      continue;
    }
    std::istringstream cells(line);
    std::string mesh, level;
    std::getline(cells, mesh, '\t');
    std::getline(cells, level, '\t');
    if (mesh == row.mesh && level == row.level) {
      out << line << '\n';
      found = true;
    } else if (other.empty() && mesh != row.mesh) {
      other = line;
    }
  }
  if (!found) throw Error(fmt::format("{}: no cloud of {} at level {}", manifest, row.mesh, row.level));
  out << other << '\n';
  return path;
}

std::vector<Row> rows_of(const std::string& manifest, const std::vector<std::string>& meshes) {
  std::ifstream in(manifest);
  if (!in) throw Error("cannot read manifest " + manifest);
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    Row r;
    std::getline(cells, r.mesh, '\t');
    std::getline(cells, r.level, '\t');
    for (const auto& m : meshes)
      if (m == r.mesh) rows.push_back(r);
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"the feature net's validation figures per mesh and noise level"};
  std::string model_path, manifest;
  std::vector<std::string> meshes;
  size_t patches = 500;
  int threads = 0;
  app.add_option("--model", model_path, "a feature net's best.pt or checkpoint.pt")->required();
  app.add_option("--meshes", meshes, "meshes of the manifest (default: the model's validation meshes)")->delimiter(',');
  app.add_option("--manifest", manifest, "a dataset manifest (default: the model's own)");
  app.add_option("--patches", patches, "patches per mesh and level")->capture_default_str();
  app.add_option("-j,--threads", threads)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    configure_torch_runtime(threads);
    LoadedModel loaded = load_model(model_path);
    if (loaded.model->kind() != ModelKind::FeatureNormals) throw Error(model_path + ": not a feature net");
    TrainConfig config = loaded.config;
    if (meshes.empty()) meshes = config.data.validation_meshes;
    if (manifest.empty()) manifest = config.data.manifest;
    const std::string subset = (std::filesystem::path(manifest).parent_path() / ".feature_validation.tsv").string();
    std::printf("| mesh | level | pair RMS (deg) | sharp normal (deg) | PCA normal (deg) | membership | patches |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    double pair2 = 0, sharp2 = 0, pca2 = 0, members = 0, count = 0;
    for (const Row& row : rows_of(manifest, meshes)) {
      config.data.manifest = write_subset_manifest(manifest, row, subset);
      PatchDatasetParams params = dataset_params(config);
      params.validation_meshes = {row.mesh};
      params.validation_patches_per_mesh = patches;
      params.threads = threads;
      params.height_map.threads = threads;
      const PatchDataset data(params);
      const ValidationResult v = validate_model(*loaded.model, config, data, 256);
      std::printf("| %s | %s | %.2f | %.2f | %.2f | %.3f | %zu |\n", row.mesh.c_str(), row.level.c_str(),
                  v.pair_rms_angle_deg, v.surface_rms_angle_deg, v.pca_rms_angle_deg, v.membership_accuracy, v.count);
      std::fflush(stdout);
      auto sq = [](double deg) { return deg * deg; };
      pair2 += sq(v.pair_rms_angle_deg) * v.count;
      sharp2 += sq(v.surface_rms_angle_deg) * v.count;
      pca2 += sq(v.pca_rms_angle_deg) * v.count;
      members += v.membership_accuracy * v.count;
      count += v.count;
    }
    std::filesystem::remove(subset);
    if (count > 0)
      std::printf("| all | | %.2f | %.2f | %.2f | %.3f | %.0f |\n", std::sqrt(pair2 / count), std::sqrt(sharp2 / count),
                  std::sqrt(pca2 / count), members / count, count);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "feature_validation: %s\n", e.what());
    return 1;
  }
  return 0;
}
