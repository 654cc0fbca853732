#include "infer/model_manifest.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/sha256.h"

namespace dfnf {

namespace fs = std::filesystem;

namespace {

const char* const kKinds[] = {"classifier", "feature", "nonfeature"};

// The best row (lowest val_loss) and the row count of a dfnf-train metrics.csv.
ModelRecord read_metrics(const std::string& path, const std::string& kind) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open (the model folder needs each model's metrics.csv)");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) header.push_back(cell);
  }
  auto column = [&](const std::string& name) {
    for (size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    throw Error(path + ": no column '" + name + "'");
  };
  const size_t epoch = column("epoch"), val = column("val_loss"), precision = column("precision"), recall = column("recall"),
               angle = column("rms_angle_deg");
  auto optional_column = [&](const std::string& name) {  // absent from older runs' files
    for (size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return c;
    return std::string::npos;
  };
  const size_t pair = optional_column("pair_rms_angle_deg"), membership = optional_column("membership_accuracy"),
               threshold = optional_column("threshold");
  ModelRecord record;
  record.kind = kind;
  bool any = false;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (cells.size() != header.size()) throw Error(fmt::format("{}:{}: {} cells, the header has {}", path, row, cells.size(), header.size()));
    try {
      const double loss = std::stod(cells[val]);
      record.epochs = std::stoi(cells[epoch]);
      if (!any || loss < record.val_loss) {
        record.val_loss = loss;
        record.best_epoch = record.epochs;
        record.precision = std::stod(cells[precision]);
        record.recall = std::stod(cells[recall]);
        record.rms_angle_deg = std::stod(cells[angle]);
        if (pair != std::string::npos) record.pair_rms_angle_deg = std::stod(cells[pair]);
        if (membership != std::string::npos) record.membership_accuracy = std::stod(cells[membership]);
        if (threshold != std::string::npos) record.threshold = std::stod(cells[threshold]);
      }
      any = true;
    } catch (const std::logic_error&) {
      throw Error(fmt::format("{}:{}: not a number", path, row));
    }
  }
  if (!any) throw Error(path + ": no epochs recorded");
  return record;
}

std::string json_list(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", \"" : "\"") + items[i] + "\"";
  return out + "]";
}

}  // namespace

ModelManifest describe_model_folder(const std::string& folder) {
  ModelManifest m;
  for (const char* kind : kKinds) {
    const fs::path dir = fs::path(folder) / kind;
    m.models.push_back(read_metrics((dir / "metrics.csv").string(), kind));
    for (const char* file : {"best.pt", "config.yaml", "metrics.csv"}) {
      const fs::path path = dir / file;
      if (!fs::exists(path)) throw Error(path.string() + ": missing");
      m.files[std::string(kind) + "/" + file] = sha256_file(path.string());
    }
  }
  return m;
}

void write_model_manifest(const std::string& folder, const ModelManifest& m) {
  std::string models;
  for (size_t i = 0; i < m.models.size(); ++i) {
    const ModelRecord& r = m.models[i];
    models += fmt::format("{}\n    {{\"kind\": \"{}\", \"epochs\": {}, \"best_epoch\": {}, \"val_loss\": {:.6g}, \"precision\": {:.4f}, "
                          "\"recall\": {:.4f}, \"rms_angle_deg\": {:.3f}, \"pair_rms_angle_deg\": {:.3f}, "
                          "\"membership_accuracy\": {:.4f}, \"threshold\": {:.2f}}}",
                          i ? "," : "", r.kind, r.epochs, r.best_epoch, r.val_loss, r.precision, r.recall, r.rms_angle_deg,
                          r.pair_rms_angle_deg, r.membership_accuracy, r.threshold);
  }
  std::string files;
  for (const auto& [path, sum] : m.files) files += fmt::format("{}\n    \"{}\": \"{}\"", files.empty() ? "" : ",", path, sum);
  std::vector<std::string> levels;
  for (double l : m.noise_levels) levels.push_back(fmt::format("{:g}", l));
  std::string level_list = "[";
  for (size_t i = 0; i < levels.size(); ++i) level_list += (i ? ", " : "") + levels[i];
  level_list += "]";
  const std::string text = fmt::format(
      "{{\n  \"format\": \"dfnf-models\",\n  \"version\": 1,\n  \"commit\": \"{}\",\n  \"config\": \"{}\",\n"
      "  \"training_meshes\": {},\n  \"validation_meshes\": {},\n  \"noise_levels\": {},\n  \"models\": [{}\n  ],\n"
      "  \"files\": {{{}\n  }}\n}}\n",
      m.commit, m.config, json_list(m.training_meshes), json_list(m.validation_meshes), level_list, models, files);
  write_file_atomically((fs::path(folder) / "manifest.json").string(), [&](std::ostream& out) { out << text; });
}

ModelManifest read_model_manifest(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);  // JSON is YAML
  } catch (const YAML::BadFile&) {
    throw Error(path + ": cannot open");
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}:{}: not valid JSON: {}", path, e.mark.line + 1, e.msg));
  }
  auto require = [&](const YAML::Node& node, const std::string& key) {
    if (!node.IsMap() || !node[key]) throw Error(path + ": missing key '" + key + "'");
    return node[key];
  };
  try {
    if (require(root, "format").as<std::string>() != "dfnf-models") throw Error(path + ": 'format' is not dfnf-models");
    if (require(root, "version").as<int>() != 1) throw Error(path + ": unsupported 'version' (this dfnf reads 1)");
    ModelManifest m;
    m.commit = require(root, "commit").as<std::string>();
    m.config = require(root, "config").as<std::string>();
    m.training_meshes = require(root, "training_meshes").as<std::vector<std::string>>();
    m.validation_meshes = require(root, "validation_meshes").as<std::vector<std::string>>();
    m.noise_levels = require(root, "noise_levels").as<std::vector<double>>();
    for (const YAML::Node& model : require(root, "models")) {
      ModelRecord r;
      r.kind = require(model, "kind").as<std::string>();
      r.epochs = require(model, "epochs").as<int>();
      r.best_epoch = require(model, "best_epoch").as<int>();
      r.val_loss = require(model, "val_loss").as<double>();
      m.models.push_back(r);
    }
    const YAML::Node files = require(root, "files");
    if (!files.IsMap()) throw Error(path + ": 'files' must map paths to checksums");
    for (const auto& item : files) m.files[item.first.as<std::string>()] = item.second.as<std::string>();
    return m;
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}:{}: wrong type: {}", path, e.mark.line + 1, e.msg));
  }
}

bool verify_model_folder(const std::string& folder) {
  const fs::path path = fs::path(folder) / "manifest.json";
  if (!fs::exists(path)) return false;
  const ModelManifest m = read_model_manifest(path.string());
  for (const char* kind : kKinds)
    if (!m.files.count(std::string(kind) + "/best.pt"))
      throw Error(path.string() + ": lists no " + kind + "/best.pt");
  for (const auto& [file, sum] : m.files) {
    const fs::path target = fs::path(folder) / file;
    if (!fs::exists(target)) throw Error(target.string() + ": missing (listed in " + path.string() + ")");
    const std::string actual = sha256_file(target.string());
    if (actual != sum)
      throw Error(fmt::format("{}: checksum {} does not match {} ({}): the file is corrupt or from another model", target.string(),
                              actual.substr(0, 12), path.string(), sum.substr(0, 12)));
  }
  return true;
}

}  // namespace dfnf
