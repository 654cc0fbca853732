#include "data/build_dataset.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "io/point_cloud_io.h"
#include "ground_truth/procedural_cad.h"
#include "ground_truth/procedural_smooth.h"
#include "io/read_mesh.h"

namespace dfnf {

namespace fs = std::filesystem;

std::string noisy_file_name(double level) { return fmt::format("noise_{}.ply", level); }

std::string dataset_config_to_yaml(const DatasetConfig& c) {
  std::string levels;
  for (double l : c.noise_levels) levels += fmt::format("{}{}", levels.empty() ? "" : ", ", l);
  const auto& g = c.ground_truth;
  return fmt::format(
      "dataset:\n  meshes_dir: \"{}\"\n  split: \"{}\"\n  output: \"{}\"\n  noise_levels: [{}]\n  seed: {}\n"
      "  ascii: {}\n  rotate: {}\n  threads: {}\nsampling:\n  num_points: {}\n  scan_viewpoints: {}\n  scan_distance: {}\n"
      "  scan_max_incidence_deg: {}\nground_truth:\n"
      "  sharp_angle_deg: {}\n  crease_scale: {}\n  crease_min_length: {}\n  spacing_k: {}\n  pair_rule: {}\n  across_radius: {}\n  patch_radius: {}\n  feature_band: {}\n  sigma_f: {}\n"
      "  balance_threshold: {}\nprocedural:\n  count: {}\n  smooth_count: {}\n  seed: {}\n  levels_per_shape: {}\n",
      c.meshes_dir, c.split, c.output, levels, c.seed, c.ascii, g.rotate, g.threads, g.sampling.num_points,
      g.scan.viewpoints, g.scan.distance, g.scan.max_incidence_deg,
      g.sharp.angle_deg, g.crease_scale, g.crease_min_length, g.spacing.k, pair_rule_name(g.labels.pair_rule),
      g.labels.across_radius, g.labels.patch_radius, g.labels.feature_band, g.labels.sigma_f,
      g.labels.balance_threshold, c.procedural.count, c.procedural.smooth_count, c.procedural.seed, c.procedural.levels_per_shape);
}

namespace {

// One mesh of the dataset: a file of the split, or procedural shape `procedural_index` of a kind.
struct DatasetMesh {
  enum class Kind { file, cad, smooth };
  std::string name, file;
  Kind kind = Kind::file;
  long procedural_index = -1;
};

// The noise levels of one mesh: all of them, or levels_per_shape drawn for a procedural shape.
std::vector<size_t> levels_of(const DatasetConfig& config, const DatasetMesh& mesh) {
  std::vector<size_t> levels(config.noise_levels.size());
  std::iota(levels.begin(), levels.end(), 0);
  const size_t keep = config.procedural.levels_per_shape;
  if (mesh.procedural_index < 0 || keep == 0 || keep >= levels.size()) return levels;
  std::mt19937_64 rng(derive_seed(config.procedural.seed, mesh.name, 3));
  std::shuffle(levels.begin(), levels.end(), rng);
  levels.resize(keep);
  std::sort(levels.begin(), levels.end());
  return levels;
}

// The folders a run creates, so that a failed run removes what it wrote and nothing else: a
// folder that existed before the run is never removed.
class CreatedFolders {
 public:
  void make(const fs::path& folder) {
    if (fs::exists(folder)) return;
    fs::create_directories(folder);
    created_.push_back(folder);
  }
  // Newest first: a mesh folder before the output folder that holds it.
  void remove_all() noexcept {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) {
      std::error_code ec;
      fs::remove_all(*it, ec);
    }
  }

 private:
  std::vector<fs::path> created_;
};

}  // namespace

std::vector<ManifestEntry> build_dataset(const DatasetConfig& config, const DatasetProgress& progress) {
  if (config.split.empty() && config.procedural.count == 0 && config.procedural.smooth_count == 0)
    throw Error("the dataset would hold no mesh: the split is empty (dataset.split) and there are no procedural shapes "
                "(procedural.count, procedural.smooth_count; --procedural, --procedural-smooth)");
  const std::string meshes_dir = config.meshes_dir.empty() ? default_meshes_dir() : config.meshes_dir;
  std::vector<DatasetMesh> meshes;
  if (!config.split.empty())
    for (const std::string& name : read_split(config.split))
      meshes.push_back({name, (fs::path(meshes_dir) / (name + ".off")).string()});
  // Fail before any work if a mesh is missing, not halfway through.
  for (const DatasetMesh& m : meshes)
    if (!fs::exists(m.file))
      throw Error(m.file + ": mesh '" + m.name + "' of split " + config.split +
                  " not found; run datasets/get_meshes.sh, or set dataset.meshes_dir");
  for (size_t k = 0; k < config.procedural.count; ++k)
    meshes.push_back({procedural_name(config.procedural.seed, k), "", DatasetMesh::Kind::cad, static_cast<long>(k)});
  for (size_t k = 0; k < config.procedural.smooth_count; ++k)
    meshes.push_back(
        {procedural_smooth_name(config.procedural.seed, k), "", DatasetMesh::Kind::smooth, static_cast<long>(k)});
  const CloudWriteOptions ply{!config.ascii};
  std::vector<ManifestEntry> entries;
  size_t total = 0;
  for (const DatasetMesh& m : meshes) total += levels_of(config, m).size();
  CreatedFolders created;
  try {
    created.make(config.output);
    // An earlier dataset in this folder is about to be overwritten cloud by cloud: its manifest
    // and config go first, so that a run that fails half-way leaves no manifest describing
    // clouds it replaced (both are outputs of this run, written again at the end).
    for (const char* own : {"manifest.tsv", "dataset.yaml"}) fs::remove(fs::path(config.output) / own);
    for (const DatasetMesh& m : meshes) {
      const std::string& name = m.name;
      const fs::path folder = fs::path(config.output) / name;
      TriangleMesh source;
      created.make(folder);
      if (m.kind != DatasetMesh::Kind::file) {
        source = m.kind == DatasetMesh::Kind::cad
                     ? make_procedural_cad_mesh(derive_seed(config.procedural.seed, "procedural-cad", m.procedural_index))
                     : make_procedural_smooth_mesh(
                           derive_seed(config.procedural.seed, "procedural-smooth", m.procedural_index));
        write_mesh((folder / "mesh.off").string(), source);
      } else {
        source = read_mesh(m.file);
      }
      MeshGroundTruth truth = prepare_mesh_ground_truth(name, std::move(source), config.seed, config.ground_truth);
      PointCloud clean;
      clean.points = truth.clean.points;
      clean.normals = truth.clean.normals;
      clean.set_scalar("face", std::vector<float>(truth.clean.faces.begin(), truth.clean.faces.end()));
      write_point_cloud((folder / "clean.ply").string(), clean, ply);
      for (const size_t l : levels_of(config, m)) {
        const double level = config.noise_levels[l];
        const uint64_t noise_seed = derive_seed(config.seed, name, 100 + l);
        const LabeledCloud cloud = make_labeled_cloud(truth, level, noise_seed, config.ground_truth);
        ManifestEntry e;
        e.mesh = name;
        e.level = level;
        e.sigma = cloud.sigma;
        e.diagonal = truth.diagonal;
        e.r_avg = cloud.r_avg;
        e.points = cloud.noisy.size();
        for (size_t i = 0; i < cloud.labels.size(); ++i) {
          e.feature += cloud.labels.feature[i];
          e.balance += cloud.labels.balance[i];
        }
        e.sharp = cloud.sharp_points;
        e.seed = noise_seed;
        e.rotation = truth.rotation;
        e.clean = name + "/clean.ply";
        e.noisy = name + "/" + noisy_file_name(level);
        write_point_cloud((folder / noisy_file_name(level)).string(), labeled_cloud_to_ply(cloud.noisy, cloud.labels), ply);
        entries.push_back(e);
        if (progress) progress(e, entries.size(), total);
      }
    }
    write_file_atomically((fs::path(config.output) / "dataset.yaml").string(),
                          [&](std::ostream& out) { out << dataset_config_to_yaml(config); });
    write_manifest((fs::path(config.output) / "manifest.tsv").string(), entries);
  } catch (...) {
    created.remove_all();  // no half dataset: only the folders this run made
    throw;
  }
  return entries;
}

}  // namespace dfnf
