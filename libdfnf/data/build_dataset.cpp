#include "data/build_dataset.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "io/point_cloud_io.h"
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
      "  ascii: {}\n  rotate: {}\n  threads: {}\nsampling:\n  num_points: {}\nground_truth:\n"
      "  sharp_angle_deg: {}\n  spacing_k: {}\n  patch_radius: {}\n  feature_band: {}\n  sigma_f: {}\n"
      "  balance_threshold: {}\n",
      c.meshes_dir, c.split, c.output, levels, c.seed, c.ascii, g.rotate, g.threads, g.sampling.num_points,
      g.sharp.angle_deg, g.spacing.k, g.labels.patch_radius, g.labels.feature_band, g.labels.sigma_f,
      g.labels.balance_threshold);
}

std::vector<ManifestEntry> build_dataset(const DatasetConfig& config, const DatasetProgress& progress) {
  const std::string meshes_dir = config.meshes_dir.empty() ? default_meshes_dir() : config.meshes_dir;
  const std::vector<std::string> names = read_split(config.split);
  // Fail before any work if a mesh is missing, not halfway through.
  for (const std::string& name : names) {
    const fs::path file = fs::path(meshes_dir) / (name + ".off");
    if (!fs::exists(file))
      throw Error(file.string() + ": mesh '" + name + "' of split " + config.split +
                  " not found; run datasets/get_meshes.sh, or set dataset.meshes_dir");
  }
  const PlyWriteOptions ply{!config.ascii};
  std::vector<ManifestEntry> entries;
  const size_t total = names.size() * config.noise_levels.size();
  for (const std::string& name : names) {
    const std::string mesh_file = (fs::path(meshes_dir) / (name + ".off")).string();
    MeshGroundTruth truth = prepare_mesh_ground_truth(name, read_mesh(mesh_file), config.seed, config.ground_truth);
    const fs::path folder = fs::path(config.output) / name;
    PointCloud clean;
    clean.points = truth.clean.points;
    clean.normals = truth.clean.normals;
    clean.set_scalar("face", std::vector<float>(truth.clean.faces.begin(), truth.clean.faces.end()));
    write_point_cloud((folder / "clean.ply").string(), clean, ply);
    for (size_t l = 0; l < config.noise_levels.size(); ++l) {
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
  return entries;
}

}  // namespace dfnf
