#pragma once
/// \file
/// Parameters of the dataset builder; `configs/dataset.yaml` mirrors this struct section by
/// section. A missing key keeps the default below; an unknown key is an error.
#include <string>
#include <vector>

#include "data/labeled_cloud.h"

namespace dfnf {

struct DatasetConfig {
  std::string meshes_dir;  ///< "" = default_meshes_dir()
  std::string split = "datasets/splits/train.txt";
  std::string output = "build/datasets/train";
  std::vector<double> noise_levels{0.005, 0.01, 0.015, 0.02};  ///< σ / D
  uint64_t seed = 1;
  bool ascii = false;  ///< write ASCII PLY instead of binary
  GroundTruthParams ground_truth;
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
