#include "core/config_node.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "io/input_file.h"

namespace dfnf {

struct ConfigNode::State {
  std::string origin;
  std::set<std::string> consumed;  // full key paths that some struct read
};

// A stack of mapping layers, first match wins (one layer unless over() made more).
struct ConfigNode::Impl {
  std::vector<YAML::Node> nodes;
  std::vector<std::string> paths;  // "" for the root, else "a.b"
  // The layer holding `key`, or -1.
  int layer_of(const std::string& key) const {
    for (size_t l = 0; l < nodes.size(); ++l)
      if (nodes[l].IsMap() && nodes[l][key]) return static_cast<int>(l);
    return -1;
  }
};

namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? " (line " + std::to_string(mark.line + 1) + ")" : "";
}

template <class T>
void read_scalar(const YAML::Node& parent, const std::string& key, T& value, const std::string& what,
                 const std::string& origin, const std::string& full) {
  const YAML::Node child = parent[key];
  try {
    if (!child.IsScalar()) throw YAML::BadConversion(child.Mark());
    value = child.as<T>();
  } catch (const YAML::Exception&) {
    throw Error(origin + ": key '" + full + "'" + line_of(child) + " must be " + what);
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value))  // YAML's .nan and .inf: no parameter means either
      throw Error(origin + ": key '" + full + "'" + line_of(child) + " must be a finite number, not " + child.Scalar());
  }
}

// yaml-cpp keeps both entries of a repeated key and lookups find the first, so a second
// `width: 64` further down would be ignored without a word: a repeated key is an error.
void check_unique_keys(const YAML::Node& node, const std::string& path, const std::string& origin) {
  if (node.IsSequence()) {
    for (const auto& item : node) check_unique_keys(item, path, origin);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Node> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;  // finish() reports non-scalar keys
    const std::string full = join(path, kv.first.Scalar());
    const auto [it, fresh] = seen.emplace(kv.first.Scalar(), kv.first);
    if (!fresh)
      throw Error(origin + ": key '" + full + "'" + line_of(kv.first) + " appears twice (first at line " +
                  std::to_string(it->second.Mark().line + 1) + "); keep one");
    check_unique_keys(kv.second, full, origin);
  }
}

}  // namespace

ConfigNode::ConfigNode(std::shared_ptr<State> state, std::shared_ptr<Impl> impl)
    : state_(std::move(state)), impl_(std::move(impl)) {}
ConfigNode::ConfigNode(const ConfigNode&) = default;
ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
ConfigNode::~ConfigNode() = default;

ConfigNode ConfigNode::parse(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(origin + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw Error(origin + ": the top level must be a mapping of sections");
  check_unique_keys(root, "", origin);
  auto state = std::make_shared<State>();
  state->origin = origin;
  return ConfigNode(state, std::make_shared<Impl>(Impl{{root}, {""}}));
}

ConfigNode ConfigNode::load(const std::string& path) {
  return parse(read_text_file(path, "config file"), path);
}

const std::string& ConfigNode::origin() const { return state_->origin; }

bool ConfigNode::has(const std::string& key) const { return impl_->layer_of(key) >= 0; }

std::string ConfigNode::where(const std::string& key) const {
  const int l = impl_->layer_of(key);
  const std::string full = join(impl_->paths[l < 0 ? 0 : l], key);
  return state_->origin + ": key '" + full + "'" + (l >= 0 ? line_of(impl_->nodes[l][key]) : "");
}

namespace {
// Marks `key` as known in every layer and returns the full path of the layer that holds it.
std::string consume(const std::vector<std::string>& paths, int layer, const std::string& key, std::set<std::string>& consumed) {
  for (const auto& p : paths) consumed.insert(join(p, key));
  return join(paths[layer < 0 ? 0 : layer], key);
}
}  // namespace

ConfigNode ConfigNode::section(const std::string& key) const {
  auto child = std::make_shared<Impl>();
  for (size_t l = 0; l < impl_->nodes.size(); ++l) {
    const std::string full = join(impl_->paths[l], key);
    state_->consumed.insert(full);
    YAML::Node node;
    if (impl_->nodes[l].IsMap() && impl_->nodes[l][key]) {
      node = impl_->nodes[l][key];
      if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
      if (!node.IsMap())
        throw Error(state_->origin + ": key '" + full + "'" + line_of(node) + " must be a mapping (a section of keys)");
    } else {
      node = YAML::Node(YAML::NodeType::Map);
    }
    child->nodes.push_back(node);
    child->paths.push_back(full);
  }
  return ConfigNode(state_, child);
}

ConfigNode ConfigNode::over(const ConfigNode& base) const {
  auto layered = std::make_shared<Impl>(*impl_);
  layered->nodes.insert(layered->nodes.end(), base.impl_->nodes.begin(), base.impl_->nodes.end());
  layered->paths.insert(layered->paths.end(), base.impl_->paths.begin(), base.impl_->paths.end());
  return ConfigNode(state_, layered);
}

#define DFNF_READ_SCALAR(T, WHAT)                                                                    \
  void ConfigNode::read(const std::string& key, T& value) const {                                   \
    const int l = impl_->layer_of(key);                                                             \
    const std::string full = consume(impl_->paths, l, key, state_->consumed);                      \
    if (l >= 0) read_scalar(impl_->nodes[l], key, value, WHAT, state_->origin, full);               \
  }
DFNF_READ_SCALAR(int, "an integer")
DFNF_READ_SCALAR(long, "an integer")
DFNF_READ_SCALAR(unsigned long, "a non-negative integer")
DFNF_READ_SCALAR(double, "a number")
DFNF_READ_SCALAR(float, "a number")
DFNF_READ_SCALAR(bool, "true or false")
DFNF_READ_SCALAR(std::string, "a string")
#undef DFNF_READ_SCALAR

namespace {
template <class T>
void read_list(const YAML::Node& node, const std::string& what, const std::string& origin, const std::string& full,
               std::vector<T>& value) {
  if (!node.IsSequence()) throw Error(origin + ": key '" + full + "'" + line_of(node) + " must be a list of " + what);
  std::vector<T> out;
  for (const auto& item : node) {
    try {
      if (!item.IsScalar()) throw YAML::BadConversion(item.Mark());
      out.push_back(item.as<T>());
    } catch (const YAML::Exception&) {
      throw Error(origin + ": key '" + full + "'" + line_of(item) + " must be a list of " + what);
    }
  }
  value = std::move(out);
}
}  // namespace

void ConfigNode::read(const std::string& key, std::vector<double>& value) const {
  const int l = impl_->layer_of(key);
  const std::string full = consume(impl_->paths, l, key, state_->consumed);
  if (l >= 0) read_list(impl_->nodes[l][key], "numbers", state_->origin, full, value);
}

void ConfigNode::read(const std::string& key, std::vector<std::string>& value) const {
  const int l = impl_->layer_of(key);
  const std::string full = consume(impl_->paths, l, key, state_->consumed);
  if (l >= 0) read_list(impl_->nodes[l][key], "strings", state_->origin, full, value);
}

void ConfigNode::finish() const {
  std::string unknown;
  // Walks the mapping tree; a key is known if its full path was read or sectioned.
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& node,
                                                                         const std::string& path) {
    if (!node.IsMap()) return;
    for (const auto& kv : node) {
      // A key that is itself a map or a list (YAML allows it) is no key of ours.
      const std::string full = join(path, kv.first.IsScalar() ? kv.first.Scalar() : std::string("<a non-scalar key>"));
      if (!state_->consumed.count(full)) {
        unknown += (unknown.empty() ? "" : ", ") + ("'" + full + "'" + line_of(kv.first));
      } else {
        walk(kv.second, full);
      }
    }
  };
  for (size_t l = 0; l < impl_->nodes.size(); ++l) walk(impl_->nodes[l], impl_->paths[l]);
  if (!unknown.empty())
    throw Error(state_->origin + ": unknown key " + unknown + "; check the spelling against configs/ and docs/configuration.md");
}

}  // namespace dfnf
