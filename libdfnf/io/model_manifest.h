#pragma once
/// \file
/// `manifest.json` of a shipped model folder (models/default): what trained the three networks
/// and the SHA-256 of every file, so that a corrupt, truncated or mismatched model is a clear
/// error before inference starts.
///
///   {"format": "dfnf-models", "version": 1, "commit": "...", "config": "configs/cpu.yaml",
///    "training_meshes": [...], "procedural_shapes": {"cad": 300, "smooth": 100},
///    "validation_meshes": [...], "noise_levels": [...],
///    "models": [{"kind": "classifier", "epochs": 100, "best_epoch": 97, "val_loss": ...,
///                "precision": ..., "recall": ..., "rms_angle_deg": ..., "pair_rms_angle_deg": ...,
///                "membership_accuracy": ..., "threshold": ...}, ...],
///    "files": {"classifier/best.pt": "<sha256>", ...}}
///
/// Epochs and validation figures come from each model's metrics.csv (the best row by
/// validation loss, as best.pt is chosen).
#include <map>
#include <string>
#include <vector>

namespace dfnf {

struct ModelRecord {
  std::string kind;
  int epochs = 0, best_epoch = 0;
  double val_loss = 0, precision = 0, recall = 0, rms_angle_deg = 0;
  double pair_rms_angle_deg = 0, membership_accuracy = 0;  ///< a pair feature net's (0 otherwise)
  double threshold = 0;                                     ///< the classifier's, chosen on validation
};

struct ModelManifest {
  std::string commit, config;
  std::vector<std::string> training_meshes, validation_meshes;
  /// Shapes of dfnf-dataset --procedural and --procedural-smooth trained on beside
  /// training_meshes (optional in the file; 0 when absent).
  int procedural_cad = 0, procedural_smooth = 0;
  std::vector<double> noise_levels;
  std::vector<ModelRecord> models;
  std::map<std::string, std::string> files;  ///< path relative to the folder → sha256
};

/// Reads DIR/<kind>/metrics.csv and hashes DIR/<kind>/{best.pt,config.yaml,metrics.csv} for the
/// three kinds. Throws dfnf::Error naming a missing file.
ModelManifest describe_model_folder(const std::string& folder);

/// Atomic write of DIR/manifest.json.
void write_model_manifest(const std::string& folder, const ModelManifest& manifest);
/// Throws dfnf::Error naming the file and key when malformed.
ModelManifest read_model_manifest(const std::string& path);

/// When DIR/manifest.json exists: every file it lists must exist with its checksum. Throws
/// dfnf::Error naming the file otherwise. Returns false when there is no manifest.
bool verify_model_folder(const std::string& folder);

}  // namespace dfnf
