#pragma once
/// \file
/// The three trained networks that inference needs, loaded from a run folder as dfnf-train
/// writes it: DIR/classifier/best.pt, DIR/feature/best.pt and DIR/nonfeature/best.pt. Each
/// file carries the config that trained it, so the network's shape (stem, width, input size)
/// and its height-map radius come from the file, not from the user.
#include <memory>
#include <string>

#include "nn/model.h"
#include "nn/train_config.h"

namespace dfnf {

struct LoadedModel {
  std::unique_ptr<Model> model;
  TrainConfig config;
  double threshold = 0;  ///< a classifier's feature threshold chosen on validation; 0 if none stored
};

/// One weights file (best.pt or checkpoint.pt). Throws dfnf::Error naming the file when it is
/// missing, not a dfnf model, or its weights do not fit its own config.
LoadedModel load_model(const std::string& path);

struct ModelSet {
  LoadedModel classifier, feature, nonfeature;
};

/// Throws dfnf::Error naming the folder and the missing file, or a model of the wrong kind,
/// or models trained with different height-map radii.
ModelSet load_model_set(const std::string& folder);

/// The model folder a binary uses when none is given, the first that exists of:
///   1. $DFNF_MODELS, when set (returned even if it does not exist, so that the error names it);
///   2. models/default in the working directory;
///   3. next to the running binary: BIN/../../models/default (the build tree) or
///      BIN/../share/dfnf/models/default (an installed tree).
/// Else "models/default", which load_model_set() reports as missing.
std::string default_model_folder();

}  // namespace dfnf
