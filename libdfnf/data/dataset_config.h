#pragma once
/// \file
/// Parameters of the dataset builder; `configs/dataset.yaml` mirrors this struct section by
/// section. A missing key keeps the default below; an unknown key is an error.
#include <string>
#include <vector>

#include "data/labeled_cloud.h"

namespace dfnf {

/// Procedural shapes added after the split's meshes: CAD-like solids
/// (ground_truth/procedural_cad.h), then smooth solids with thin parts
/// (ground_truth/procedural_smooth.h). Shape k of each kind is named procedural_name(seed, k) or
/// procedural_smooth_name(seed, k), is drawn from a seed derived from (seed, kind, k), and goes
/// through the same ground-truth code as a mesh read from a file; its mesh is written as
/// OUTPUT/NAME/mesh.off.
struct ProceduralShapesParams {
  size_t count = 0;             ///< CAD-like shapes; 0: none
  size_t smooth_count = 0;      ///< smooth shapes; 0: none
  uint64_t seed = 1;
  size_t levels_per_shape = 0;  ///< noise levels per shape, drawn from noise_levels; 0: all of them
};

/// "cad<seed>-<k, 4 digits>", e.g. "cad1-0007".
std::string procedural_name(uint64_t seed, size_t k);
/// "smooth<seed>-<k, 4 digits>", e.g. "smooth1-0007".
std::string procedural_smooth_name(uint64_t seed, size_t k);

struct DatasetConfig {
  std::string meshes_dir;  ///< "" = default_meshes_dir()
  std::string split = "datasets/splits/train.txt";  ///< "": no named meshes (procedural shapes only)
  std::string output = "build/datasets/train";
  std::vector<double> noise_levels{0.005, 0.01, 0.015, 0.02};  ///< σ / D
  uint64_t seed = 1;
  bool ascii = false;  ///< write ASCII PLY instead of binary
  GroundTruthParams ground_truth;
  ProceduralShapesParams procedural;
};

/// Reads and validates a config. Relative paths are taken from the working directory.
/// Throws dfnf::Error naming the file, key and line of any bad or unknown key.
DatasetConfig load_dataset_config(const std::string& path);

/// $DFNF_CACHE/data/meshes, else $XDG_CACHE_HOME/dfnf/data/meshes, else ~/.cache/dfnf/data/meshes:
/// where datasets/get_meshes.sh extracts Debian's libcgal-demo meshes.
std::string default_meshes_dir();

/// Mesh names from a split file: one per line; '#' starts a comment; blank lines are skipped.
/// Throws dfnf::Error for a missing file or an empty list.
std::vector<std::string> read_split(const std::string& path);

}  // namespace dfnf
