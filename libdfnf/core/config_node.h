#pragma once
/// \file
/// Strict reading of YAML configs into plain parameter structs.
///
/// A section of the YAML mirrors one struct. A missing key keeps the struct's default; a key
/// that no struct reads, or a value of the wrong type, is an error naming the file, the full
/// key path (`dataset.sampling.num_points`) and the line.
///
///     ConfigNode root = ConfigNode::load("configs/dataset.yaml");
///     ConfigNode s = root.section("sampling");
///     s.read("num_points", params.num_points);
///     root.finish();   // throws on any key nobody read
#include <memory>
#include <string>
#include <vector>

namespace dfnf {

class ConfigNode {
 public:
  /// Parses `path`. Throws dfnf::Error on a missing file or a YAML syntax error (with line).
  static ConfigNode load(const std::string& path);
  /// Parses YAML text; `origin` names it in messages.
  static ConfigNode parse(const std::string& text, const std::string& origin);

  ConfigNode(const ConfigNode&);
  ConfigNode& operator=(const ConfigNode&);
  ~ConfigNode();

  bool has(const std::string& key) const;
  /// A mapping child. A missing key gives an empty section whose reads keep the defaults.
  ConfigNode section(const std::string& key) const;

  void read(const std::string& key, int& value) const;
  void read(const std::string& key, long& value) const;
  void read(const std::string& key, unsigned long& value) const;
  void read(const std::string& key, double& value) const;
  void read(const std::string& key, float& value) const;
  void read(const std::string& key, bool& value) const;
  void read(const std::string& key, std::string& value) const;
  void read(const std::string& key, std::vector<double>& value) const;
  void read(const std::string& key, std::vector<std::string>& value) const;

  /// A view that reads each key from this section when it has it, and from `base` otherwise:
  /// per-model override sections over shared defaults. Reads mark the key as known in both.
  ConfigNode over(const ConfigNode& base) const;

  /// Throws dfnf::Error listing every key below this node that was never read.
  void finish() const;

  /// The file (or text origin) this config came from.
  const std::string& origin() const;

  /// "file: key 'a.b' (line 3)": for messages about a value that parsed but is out of range.
  std::string where(const std::string& key) const;

 private:
  struct State;
  struct Impl;
  ConfigNode(std::shared_ptr<State> state, std::shared_ptr<Impl> impl);
  std::shared_ptr<State> state_;
  std::shared_ptr<Impl> impl_;
};

}  // namespace dfnf
