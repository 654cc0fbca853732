#include "infer/model_set.h"

#include <torch/torch.h>

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "io/model_manifest.h"
#include "nn/checkpoint.h"

namespace dfnf {

LoadedModel load_model(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": model file not found");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::bad_alloc&) {
    throw;  // not the model's fault: run_main reports it as "not enough memory"
  } catch (const std::exception& e) {
    if (std::string(e.what()).find("bad_alloc") != std::string::npos) throw std::bad_alloc();
    throw Error(path + ": not a readable dfnf model (" + std::string(e.what()).substr(0, 160) + ")");
  }
  c10::IValue config;
  try {
    archive.read("config", config);
  } catch (const std::exception&) {
    throw Error(path + ": not a dfnf model (no 'config' entry)");
  }
  std::vector<TrainConfig> configs = parse_train_configs(config.toStringRef(), path + " (its stored config)");
  LoadedModel loaded;
  loaded.config = configs.at(0);
  loaded.model = std::make_unique<Model>(loaded.config.kind, loaded.config.resnet, loaded.config.classifier_net);
  load_weights(path, *loaded.model);
  loaded.threshold = load_threshold(path);
  loaded.model->prepare_for_inference();
  return loaded;
}

std::string default_model_folder() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("DFNF_MODELS"); env && *env) return env;
  const std::string relative = "models/default";
  std::error_code ec;
  if (fs::is_directory(relative, ec)) return relative;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& candidate : {exe.parent_path() / "../../models/default", exe.parent_path() / "../share/dfnf/models/default"})
      if (fs::is_directory(candidate, ec)) return fs::weakly_canonical(candidate, ec).string();
  return relative;
}

ModelSet load_model_set(const std::string& folder) {
  if (!std::filesystem::is_directory(folder))
    throw Error(folder + ": model folder not found (expected classifier/, feature/ and nonfeature/ with best.pt each; "
                         "give it with --model or DFNF_MODELS)");
  verify_model_folder(folder);  // checksums, when the folder ships a manifest.json
  ModelSet set;
  const std::pair<LoadedModel*, ModelKind> parts[] = {{&set.classifier, ModelKind::Classifier},
                                                      {&set.feature, ModelKind::FeatureNormals},
                                                      {&set.nonfeature, ModelKind::NonFeatureNormals}};
  for (const auto& [slot, kind] : parts) {
    const std::string path = folder + "/" + model_kind_name(kind) + "/best.pt";
    *slot = load_model(path);
    if (slot->config.kind != kind)
      throw Error(path + ": holds a " + model_kind_name(slot->config.kind) + " model, not a " + model_kind_name(kind));
  }
  const double r = set.classifier.config.height_map.radius_scale;
  if (set.feature.config.height_map.radius_scale != r || set.nonfeature.config.height_map.radius_scale != r)
    throw Error(folder + ": the three models were trained with different height_map.radius_scale");
  return set;
}

}  // namespace dfnf
