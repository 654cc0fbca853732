#pragma once
/// \file
/// The check before `--resume`: a checkpoint may only be continued with a config that builds
/// the same network on the same data. Without it a changed `model.width` kept training the old
/// network (torch's load replaces the parameters, shapes and all) and labelled it with the new
/// config.
#include <string>
#include <vector>

namespace dfnf {

/// The config sections whose keys define the network and what it learns.
inline const std::vector<std::string> kResumeSections{"model", "height_map", "loss"};

/// Compares, key by key, the `sections` of the config stored in a checkpoint (`saved_yaml`) and
/// of the new run (`new_yaml`), both as train_config_to_yaml() writes them. Throws dfnf::Error
/// naming `checkpoint`, every differing key (`model.width`) with both values, and what to do.
void check_resume_config(const std::string& saved_yaml, const std::string& new_yaml, const std::string& checkpoint,
                         const std::vector<std::string>& sections = kResumeSections);

}  // namespace dfnf
