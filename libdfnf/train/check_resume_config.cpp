#include "train/check_resume_config.h"

#include <yaml-cpp/yaml.h>

#include <map>

#include "core/error.h"

namespace dfnf {

namespace {

// "a.b" -> scalar text for every leaf under `node` (lists as their emitted text).
void flatten(const YAML::Node& node, const std::string& path, std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) flatten(kv.second, path + "." + kv.first.Scalar(), out);
  } else if (node.IsScalar()) {
    out[path] = node.Scalar();
  } else if (node.IsDefined() && !node.IsNull()) {
    YAML::Emitter emitter;
    emitter << YAML::Flow << node;
    out[path] = emitter.c_str();
  }
}

std::map<std::string, std::string> keys_of(const std::string& yaml, const std::vector<std::string>& sections,
                                           const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw Error(origin + ": the stored config is not YAML (" + e.msg + ")");
  }
  std::map<std::string, std::string> out;
  for (const std::string& s : sections)
    if (root.IsMap() && root[s]) flatten(root[s], s, out);
  return out;
}

}  // namespace

void check_resume_config(const std::string& saved_yaml, const std::string& new_yaml, const std::string& checkpoint,
                         const std::vector<std::string>& sections) {
  const auto saved = keys_of(saved_yaml, sections, checkpoint);
  const auto now = keys_of(new_yaml, sections, "the new config");
  std::string differ;
  auto add = [&](const std::string& key, const std::string& was, const std::string& is) {
    differ += (differ.empty() ? "" : ", ") + key + " (checkpoint: " + was + ", config: " + is + ")";
  };
  for (const auto& [key, value] : saved) {
    const auto it = now.find(key);
    if (it == now.end()) add(key, value, "absent");
    else if (it->second != value) add(key, value, it->second);
  }
  for (const auto& [key, value] : now)
    if (!saved.count(key)) add(key, "absent", value);
  if (!differ.empty())
    throw Error(checkpoint + ": cannot resume: the config differs from the checkpoint's in " + differ +
                "; restore the old values, or train into a new run.output without --resume");
}

}  // namespace dfnf
