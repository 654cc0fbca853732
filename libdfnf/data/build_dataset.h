#pragma once
/// \file
/// The dataset builder: for each mesh of a split (and each procedural shape, CAD-like or smooth,
/// data/dataset_config.h)
/// and each of its noise levels, writes
///   OUTPUT/MESH/mesh.off               the mesh, for procedural shapes only
///   OUTPUT/MESH/clean.ply              clean samples + GT (face) normals + `face` index
///   OUTPUT/MESH/noise_LEVEL.ply        noisy cloud + labels (data/labeled_cloud_io.h)
///   OUTPUT/manifest.tsv                one row per noisy cloud (data/manifest.h)
///   OUTPUT/dataset.yaml                the resolved config
/// Height maps are not stored: training makes them on the fly.
#include <functional>
#include <string>
#include <vector>

#include "data/dataset_config.h"
#include "data/manifest.h"

namespace dfnf {

/// Called after each noisy cloud is written: (entry, done, total).
using DatasetProgress = std::function<void(const ManifestEntry&, size_t, size_t)>;

/// Throws dfnf::Error naming the mesh file for a missing or malformed mesh, or when there is no
/// mesh at all (an empty split and no procedural shapes). A failed run
/// removes the folders it created (the output folder and mesh folders that did not exist
/// before), so no half dataset is left; in a folder that existed before, files already written
/// stay valid (each is written atomically) and the manifest is written last.
std::vector<ManifestEntry> build_dataset(const DatasetConfig& config, const DatasetProgress& progress = {});

/// "noise_0.01.ply": the file name of one level.
std::string noisy_file_name(double level);

/// The resolved config as YAML text (saved beside outputs).
std::string dataset_config_to_yaml(const DatasetConfig& config);

}  // namespace dfnf
