#include "io/model_manifest.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rounded.h"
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
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  for (const ModelRecord& r : m.models)
    models.push_back({{"kind", r.kind},
                      {"epochs", r.epochs},
                      {"best_epoch", r.best_epoch},
                      {"val_loss", rounded(r.val_loss, 6)},
                      {"precision", rounded(r.precision, 4)},
                      {"recall", rounded(r.recall, 4)},
                      {"rms_angle_deg", rounded(r.rms_angle_deg, 5)},
                      {"pair_rms_angle_deg", rounded(r.pair_rms_angle_deg, 5)},
                      {"membership_accuracy", rounded(r.membership_accuracy, 4)},
                      {"threshold", rounded(r.threshold, 3)}});
  const nlohmann::ordered_json root = {{"format", "dfnf-models"},
                                       {"version", 1},
                                       {"commit", m.commit},
                                       {"config", m.config},
                                       {"training_meshes", m.training_meshes},
                                       {"procedural_shapes", {{"cad", m.procedural_cad}, {"smooth", m.procedural_smooth}}},
                                       {"validation_meshes", m.validation_meshes},
                                       {"noise_levels", m.noise_levels},
                                       {"models", models},
                                       {"files", m.files}};
  const std::string text = root.dump(2) + "\n";
  write_file_atomically((fs::path(folder) / "manifest.json").string(), [&](std::ostream& out) { out << text; });
}

ModelManifest read_model_manifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // also out_of_range: a number beyond a double
    throw Error(path + ": not valid JSON: " + e.what());
  }
  auto require = [&](const nlohmann::json& node, const char* key) -> const nlohmann::json& {
    if (!node.is_object() || !node.contains(key)) throw Error(path + ": missing key '" + key + "'");
    return node.at(key);
  };
  try {
    if (require(root, "format").get<std::string>() != "dfnf-models") throw Error(path + ": 'format' is not dfnf-models");
    if (require(root, "version").get<int>() != 1) throw Error(path + ": unsupported 'version' (this dfnf reads 1)");
    ModelManifest m;
    m.commit = require(root, "commit").get<std::string>();
    m.config = require(root, "config").get<std::string>();
    m.training_meshes = require(root, "training_meshes").get<std::vector<std::string>>();
    if (root.contains("procedural_shapes")) {
      const nlohmann::json& shapes = root.at("procedural_shapes");
      m.procedural_cad = require(shapes, "cad").get<int>();
      m.procedural_smooth = require(shapes, "smooth").get<int>();
      if (m.procedural_cad < 0 || m.procedural_smooth < 0) throw Error(path + ": 'procedural_shapes' counts must be >= 0");
    }
    m.validation_meshes = require(root, "validation_meshes").get<std::vector<std::string>>();
    m.noise_levels = require(root, "noise_levels").get<std::vector<double>>();
    const nlohmann::json& models = require(root, "models");
    if (!models.is_array()) throw Error(path + ": 'models' must be a list");
    for (const nlohmann::json& model : models) {
      ModelRecord r;
      r.kind = require(model, "kind").get<std::string>();
      r.epochs = require(model, "epochs").get<int>();
      r.best_epoch = require(model, "best_epoch").get<int>();
      r.val_loss = require(model, "val_loss").get<double>();
      m.models.push_back(r);
    }
    const nlohmann::json& files = require(root, "files");
    if (!files.is_object()) throw Error(path + ": 'files' must map paths to checksums");
    for (const auto& item : files.items()) m.files[item.key()] = item.value().get<std::string>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": wrong type: " + e.what());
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
