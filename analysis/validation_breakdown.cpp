// A trained net's validation figures broken down by mesh and noise level: what the single
// figure in metrics.csv averages over. For a classifier, two closing rows choose the threshold
// as the trainer does, on all the meshes' patches and on the CAD-like ones (all but --smooth and
// the meshes without feature points).
// For each (mesh, level) of the manifest it makes the same
// kind of validation patches the trainer makes (--patches of them, drawn from that
// mesh's feature points at that level) and prints one Markdown row.
//
//   build/analysis/validation_breakdown --model build/runs/cpu/feature/best.pt
//                              [--meshes dragknob,cow,cad1-0000] [--patches 500] [--manifest M]
// Meshes default to the model's own validation meshes, the manifest (--manifest) to its own.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/runtime.h"
#include "data/labeled_cloud_io.h"
#include "data/manifest.h"
#include "geometry/kd_tree.h"
#include "geometry/two_plane_fit.h"
#include "infer/inference_params.h"
#include "infer/model_set.h"
#include "nn/torch_runtime.h"
#include "train/trainer.h"

using namespace dfnf;

namespace {


// The membership that the noisy patch supports when the truth is handed over: each of the two
// planes fitted to the neighbours whose own face it is (geometry/two_plane_fit.h, one round),
// then the face nearer to p as a half-plane. A ceiling estimate for what a net can read there.
struct Ceiling {
  double membership = 0;
  double pair_rms_deg = 0;  ///< the two fitted planes against the pair, after the best matching
  size_t count = 0;
};

Ceiling oracle_two_plane_membership(const std::string& cloud_path, double r_avg, size_t max_points) {
  Points noisy;
  PointLabels labels;
  read_labeled_cloud(cloud_path, noisy, labels);
  const KdTree tree(noisy);
  std::vector<size_t> features;
  for (size_t i = 0; i < noisy.size(); ++i)
    if (labels.feature[i] && labels.theta[i] > 0) features.push_back(i);
  const size_t stride = std::max<size_t>(1, features.size() / std::max<size_t>(1, max_points));
  TwoPlaneParams params;
  params.iterations = 1;  // the planes of the neighbours' true faces, not reassigned by residuals
  std::vector<Neighbor> patch;
  size_t right = 0, count = 0;
  double pair2 = 0;
  auto angle2 = [](const Vec3& x, const Vec3& y) { return std::pow(std::acos(std::min(1.0, std::abs(x.dot(y)))), 2); };
  for (size_t k = 0; k < features.size(); k += stride) {
    const size_t i = features[k];
    tree.radius_search(noisy[i], params.radius * r_avg, patch);
    const TwoPlaneResult fit = fit_two_planes(noisy, labels.normal, patch, noisy[i], labels.n1[i], labels.n2[i], r_avg, params);
    const Vec3& own = labels.normal[i];
    const Vec3& other = std::abs(labels.n1[i].dot(own)) >= std::abs(labels.n2[i].dot(own)) ? labels.n2[i] : labels.n1[i];
    right += std::abs(fit.normal.dot(own)) >= std::abs(fit.normal.dot(other));
    pair2 += std::min(angle2(fit.n1, labels.n1[i]) + angle2(fit.n2, labels.n2[i]),
                      angle2(fit.n1, labels.n2[i]) + angle2(fit.n2, labels.n1[i]));
    ++count;
  }
  if (count == 0) return {};
  return {static_cast<double>(right) / count, std::sqrt(pair2 / (2.0 * count)) * 180 / M_PI, count};
}

// The manifest of one cloud, for the validation patches, plus one cloud of another mesh: the
// dataset needs a training mesh. Written next to the full manifest, whose paths it shares.
// `rows` and one row of a mesh they do not hold (a dataset needs a training mesh).
void write_manifest_with_other(const std::vector<ManifestEntry>& all, std::vector<ManifestEntry> rows, const std::string& path) {
  const auto held = [&](const ManifestEntry& e) {
    return std::any_of(rows.begin(), rows.end(), [&](const ManifestEntry& r) { return r.mesh == e.mesh; });
  };
  const auto other = std::find_if(all.begin(), all.end(), [&](const ManifestEntry& e) { return !held(e); });
  if (other == all.end()) throw Error("the manifest holds no mesh but the validation meshes");
  rows.push_back(*other);
  write_manifest(path, rows);
}

// The validation patches of `meshes` (patches per mesh) from the manifest at `subset`.
PatchDataset validation_data(TrainConfig config, const std::string& subset, const std::vector<std::string>& meshes,
                             size_t patches, int threads) {
  config.data.manifest = subset;
  PatchDatasetParams params = dataset_params(config);
  params.validation_meshes = meshes;
  params.validation_patches_per_mesh = patches;
  params.threads = threads;
  params.height_map.threads = threads;
  return PatchDataset(params);
}

std::string level_text(double level) { return fmt::format("{}", level); }

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"the feature net's validation figures per mesh and noise level"};
  std::string model_path, manifest;
  std::vector<std::string> meshes, smooth_meshes{"cow"};
  size_t patches = 500;
  int threads = 0;
  app.add_option("--model", model_path, "a classifier's or feature net's best.pt or checkpoint.pt")->required();
  app.add_option("--meshes", meshes, "meshes of the manifest (default: the model's validation meshes)")->delimiter(',');
  app.add_option("--manifest", manifest, "a dataset manifest (default: the model's own)");
  app.add_option("--smooth", smooth_meshes, "meshes left out of the CAD-like aggregates, beside those without feature points")->delimiter(',')->capture_default_str();
  app.add_option("--patches", patches, "patches per mesh and level")->capture_default_str();
  app.add_option("-j,--threads", threads)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    configure_torch_runtime(threads);
    LoadedModel loaded = load_model(model_path);
    const bool classifier = loaded.model->kind() == ModelKind::Classifier;
    if (loaded.model->kind() == ModelKind::NonFeatureNormals) throw Error(model_path + ": not a classifier or feature net");
    const double threshold = loaded.threshold > 0 ? loaded.threshold : kPaperFeatureThreshold;
    TrainConfig config = loaded.config;
    if (meshes.empty()) meshes = config.data.validation_meshes;
    if (manifest.empty()) manifest = config.data.manifest;
    const std::string subset = (std::filesystem::path(manifest).parent_path() / ".validation_breakdown.tsv").string();
    if (classifier) {
      std::printf("classifier threshold %.2f\n\n| mesh | level | precision | recall | patches |\n|---|---|---|---|---|\n", threshold);
    } else {
    std::printf("| mesh | level | pair RMS (deg) | sharp normal (deg) | PCA normal (deg) | membership | ceiling | oracle-fit pair RMS (deg) | patches |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    }
    // Aggregates: every row; the CAD-like meshes at every level and at 1 %: all but --smooth
    // and the meshes without a feature point at any level (the procedural smooth shapes).
    struct Sum {
      double pair2 = 0, sharp2 = 0, pca2 = 0, members = 0, count = 0, ceiling = 0, fit2 = 0;
    };
    std::map<std::string, Sum> sums;
    const std::filesystem::path folder = std::filesystem::path(manifest).parent_path();
    const std::vector<ManifestEntry> all = read_manifest(manifest);
    std::set<std::string> with_features;
    for (const ManifestEntry& row : all)
      if (row.feature > 0) with_features.insert(row.mesh);
    auto is_smooth = [&](const std::string& mesh) {
      return !with_features.count(mesh) || std::find(smooth_meshes.begin(), smooth_meshes.end(), mesh) != smooth_meshes.end();
    };
    for (const ManifestEntry& row : all) {
      if (std::find(meshes.begin(), meshes.end(), row.mesh) == meshes.end()) continue;
      write_manifest_with_other(all, {row}, subset);
      const PatchDataset data = validation_data(config, subset, {row.mesh}, patches, threads);
      const ValidationResult v = validate_model(*loaded.model, config, data, 256, threshold);
      if (classifier) {
        std::printf("| %s | %s | %.3f | %.3f | %zu |\n", row.mesh.c_str(), level_text(row.level).c_str(), v.precision, v.recall, v.count);
        std::fflush(stdout);
        continue;
      }
      const Ceiling ceiling = oracle_two_plane_membership((folder / row.noisy).string(), row.r_avg, patches);
      std::printf("| %s | %s | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f | %zu |\n", row.mesh.c_str(), level_text(row.level).c_str(),
                  v.pair_rms_angle_deg, v.surface_rms_angle_deg, v.pca_rms_angle_deg, v.membership_accuracy,
                  ceiling.membership, ceiling.pair_rms_deg, v.count);
      const bool smooth = is_smooth(row.mesh);
      std::vector<std::string> groups{"all"};
      if (!smooth) groups.push_back("CAD-like");
      if (!smooth && std::abs(row.level - 0.01) < 1e-12) groups.push_back("CAD-like at 1 %");
      for (const std::string& g : groups) {
        Sum& t = sums[g];
        auto sq = [](double deg) { return deg * deg; };
        t.pair2 += sq(v.pair_rms_angle_deg) * v.count;
        t.sharp2 += sq(v.surface_rms_angle_deg) * v.count;
        t.pca2 += sq(v.pca_rms_angle_deg) * v.count;
        t.members += v.membership_accuracy * v.count;
        t.ceiling += ceiling.membership * v.count;
        t.fit2 += sq(ceiling.pair_rms_deg) * v.count;
        t.count += v.count;
      }
    }
    if (classifier) {
      // The trainer's figure for the meshes together and for the CAD-like ones: the threshold
      // chosen on their patches (the highest recall at precision >= 0.85), `patches` per mesh.
      std::vector<std::string> cad_like;
      for (const std::string& m : meshes)
        if (!is_smooth(m)) cad_like.push_back(m);
      for (const auto& [group, members] : {std::pair{"all", meshes}, std::pair{"CAD-like", cad_like}}) {
        if (members.empty()) continue;
        std::vector<ManifestEntry> rows;
        std::copy_if(all.begin(), all.end(), std::back_inserter(rows), [&](const ManifestEntry& e) {
          return std::find(members.begin(), members.end(), e.mesh) != members.end();
        });
        write_manifest_with_other(all, rows, subset);
        const PatchDataset data = validation_data(config, subset, members, patches, threads);
        const ValidationResult v = validate_model(*loaded.model, config, data, 256);
        std::printf("| %s, threshold chosen on them: %.2f | | %.3f | %.3f | %zu |\n", group, v.threshold, v.precision,
                    v.recall, v.count);
        std::fflush(stdout);
      }
    }
    std::filesystem::remove(subset);
    for (const char* g : {"all", "CAD-like", "CAD-like at 1 %"}) {
      const auto it = sums.find(g);
      if (it == sums.end()) continue;
      const Sum& t = it->second;
      std::printf("| %s | | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f | %.0f |\n", g, std::sqrt(t.pair2 / t.count),
                  std::sqrt(t.sharp2 / t.count), std::sqrt(t.pca2 / t.count), t.members / t.count, t.ceiling / t.count,
                  std::sqrt(t.fit2 / t.count), t.count);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "validation_breakdown: %s\n", e.what());
    return 1;
  }
  return 0;
}
