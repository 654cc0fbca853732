// dfnf-compare: dfnf and the classical baselines on the clouds of a dataset, side by side in
// one process, written as Markdown tables and JSON Lines (libdfnf/comparison).
//
//   dfnf-compare --dataset build/datasets/test --model models/default --levels 0.01,0.015
//                --output results/table1.md [--mesh fandisk,joint] [--outliers 0.03,0.06]
//                [--baselines configs/baselines.yaml] [--config configs/infer.yaml]
//                [--tables normals,filtered-normals,rmse,chamfer,classification,iterations,timing]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>

#include "baselines/baseline_config.h"
#include "core/atomic_file.h"
#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "inference_options.h"
#include "data/dataset_config.h"
#include "data/labeled_cloud.h"
#include "comparison/comparison_tables.h"
#include "io/point_cloud_io.h"
#include "noise/outliers.h"
#include "nn/torch_runtime.h"

namespace {

dfnf::RowLabel make_label(const std::string& kind) {
  if (kind == "mesh") return [](const dfnf::CloudComparison& c) { return c.mesh; };
  if (kind == "points") return [](const dfnf::CloudComparison& c) { return fmt::format("{} {}K points", c.mesh, c.points / 1000); };
  if (kind == "outliers")
    return [](const dfnf::CloudComparison& c) { return fmt::format("{} {:g} % outliers", c.mesh, 100 * c.outliers); };
  throw dfnf::Error("--label must be mesh, points or outliers, not '" + kind + "'");
}

std::string tables_markdown(const std::vector<dfnf::CloudComparison>& rows, const std::vector<std::string>& tables,
                            const dfnf::RowLabel& label) {
  std::string md;
  for (const std::string& table : tables) {
    if (table == "normals")
      md += "#### Normals, single shot: MSAE (rad², surface GT), every method on the noisy input\n\n" +
            dfnf::normals_table(rows, label, "normals");
    else if (table == "filtered-normals")
      md += "#### Normals after filtering: MSAE (rad², surface GT) of each method's normals re-estimated on its own "
            "filtered cloud\n\n" + dfnf::normals_table(rows, label, "filter");
    else if (table == "rmse")
      md += "#### Filtering: RMSE to the mesh (×1e-3, D = 1)\n\n" + dfnf::filter_table(rows, label, dfnf::PositionMetric::rmse);
    else if (table == "chamfer")
      md += "#### Filtering: Chamfer distance to the clean samples (×1e-5, D = 1)\n\n" +
            dfnf::filter_table(rows, label, dfnf::PositionMetric::chamfer);
    else if (table == "classification")
      md += "#### Classification (ϖ > threshold) on the noisy input\n\n" + dfnf::classification_table(rows, label);
    else if (table == "iterations")
      md += "#### Per iteration, mean over these clouds: MSAE of the normals each round used, RMSE after the round\n\n" +
            dfnf::iteration_table(rows);
    else if (table == "summary")
      for (const auto& c : rows) md += dfnf::summary_table(c);
    else if (table == "timing")
      md += "#### Seconds per cloud (this machine)\n\n" + dfnf::timing_table(rows);
    else
      throw dfnf::Error("unknown table '" + table + "'");
    md += "\n";
  }
  return md;
}

}  // namespace

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  if (dfnf::refuse_low_address_space("dfnf-compare")) return dfnf::kExitError;
  CLI::App app{"dfnf-compare: dfnf against classical normal estimators and filters, as Markdown tables"};
  std::vector<std::string> datasets;
  std::string model_dir = dfnf::default_model_folder(), baselines_path = "configs/baselines.yaml", output, jsonl, meshes_dir, title = "dfnf against classical baselines",
                       label_kind = "mesh", note;
  std::vector<std::string> mesh_names, tables{"normals", "filtered-normals", "rmse", "chamfer", "classification",
                                              "iterations", "timing"};
  std::vector<double> levels, outliers{0.0};
  double outlier_radius = 0.05;
  dfnf::ComparisonParams params;
  dfnf::InferenceOptions inference;
  try {
    params.inference = inference.preload(argc, argv);
  } catch (const dfnf::Error& e) {
    std::fprintf(stderr, "dfnf-compare: %s\n", e.what());
    return dfnf::kExitError;
  }
  bool no_dfnf = false, no_oracle = false;
  app.add_option("-d,--dataset", datasets, "dataset folders (with manifest.tsv); several are compared in turn")
      ->required()->delimiter(',');
  app.add_option("-m,--model", model_dir, "dfnf model folder")->capture_default_str();
  app.add_option("-o,--output", output, "Markdown file to write")->required();
  app.add_option("--jsonl", jsonl, "also write every score as JSON Lines here");
  app.add_option("--mesh", mesh_names, "meshes to compare (default: all in the manifest)")->delimiter(',');
  app.add_option("--levels", levels, "noise levels (default: all in the manifest)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--outliers", outliers, "shares of points displaced as outliers, one run each")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--outlier-radius", outlier_radius, "outlier displacement radius, × D")
      ->capture_default_str()
      ->check(dfnf::non_negative());
  app.add_option("--baselines", baselines_path, "the classical methods' parameters (YAML)")->capture_default_str();
  app.add_option("--normals", params.normal_methods, "single-shot normal baselines")->delimiter(',')->capture_default_str();
  app.add_option("--filters", params.filter_methods, "filter baselines")->delimiter(',')->capture_default_str();
  app.add_flag("--no-dfnf", no_dfnf, "baselines only");
  app.add_flag("--no-oracle", no_oracle, "skip the oracle and floor updates and the exact-surface reference");
  inference.add_to(app, params.inference,
                   "kappa for the oracle and the floor, and at most for dfnf; given here, dfnf runs exactly this many "
                   "passes (the baselines': --baselines)");
  app.add_flag("--outlier-step", params.outlier_step, "dfnf flags statistical outliers first (dfnf-infer --outliers)");
  app.add_option("--tables", tables, "tables to write")->delimiter(',')->capture_default_str();
  app.add_option("--label", label_kind, "row label: mesh, points or outliers")->capture_default_str();
  app.add_option("--title", title, "Markdown title")->capture_default_str();
  app.add_option("--note", note, "a line under the title (the command that made the file)");
  std::string save_clouds;
  app.add_option("--save-clouds", save_clouds, "write every method's output cloud here as MESH_LEVEL_METHOD_PROTOCOL.ply");
  app.add_option("--meshes", meshes_dir, "folder of NAME.off (default: the datasets/get_meshes.sh cache)");
  app.add_option("-j,--threads", params.threads, "threads, 0 = all cores")->capture_default_str()->check(dfnf::non_negative());
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  dfnf::exit_on_interrupt();
  params.threads = dfnf::cap_threads(params.threads);
  params.dfnf = !no_dfnf;
  inference.apply(app, params.inference);
  for (auto* names : {&params.normal_methods, &params.filter_methods})  // --filters "" means none
    names->erase(std::remove(names->begin(), names->end(), std::string()), names->end());
  params.oracle = !no_oracle;

  return dfnf::run_main("the comparison", [&] {
    const dfnf::RowLabel label = make_label(label_kind);
    std::vector<dfnf::OutputPath> outputs{{output, "--output", {"md"}}};
    if (!jsonl.empty()) outputs.push_back({jsonl, "--jsonl", {"jsonl", "json"}});
    if (!save_clouds.empty()) outputs.push_back({save_clouds, "--save-clouds", {}, /*folder=*/true});
    std::vector<dfnf::InputPath> inputs{{model_dir, "--model"},
                                        {meshes_dir.empty() ? dfnf::default_meshes_dir() : meshes_dir, "--meshes"},
                                        {baselines_path, "--baselines"}};
    for (const std::string& dataset : datasets) inputs.push_back({dataset, "--dataset"});
    dfnf::check_outputs(outputs, inputs);
    params.baselines = dfnf::load_baseline_config(baselines_path);
    spdlog::info("baselines from {}:\n{}", baselines_path, dfnf::format_baseline_config(params.baselines));
    dfnf::configure_torch_runtime(params.threads);
    struct Selected {
      std::string dataset;
      dfnf::ManifestEntry entry;
    };
    std::vector<Selected> selected;
    for (const std::string& dataset : datasets) {
      const std::string manifest_path = (std::filesystem::path(dataset) / "manifest.tsv").string();
      const auto entries = dfnf::read_manifest(manifest_path);
      for (const std::string& name : mesh_names)
        if (std::none_of(entries.begin(), entries.end(), [&](const dfnf::ManifestEntry& e) { return e.mesh == name; }))
          throw dfnf::Error(manifest_path + ": no mesh '" + name + "'");
      for (const auto& e : entries) {
        const bool mesh_ok = mesh_names.empty() || std::count(mesh_names.begin(), mesh_names.end(), e.mesh);
        bool level_ok = levels.empty();
        for (double l : levels) level_ok |= std::abs(l - e.level) < 1e-12;
        if (mesh_ok && level_ok) selected.push_back({dataset, e});
      }
    }
    if (selected.empty()) throw dfnf::Error("no cloud in the datasets matches --mesh and --levels");
    std::unique_ptr<dfnf::ModelSet> models;
    if (params.dfnf) models = std::make_unique<dfnf::ModelSet>(dfnf::load_model_set(model_dir));
    const std::string meshes = meshes_dir.empty() ? dfnf::default_meshes_dir() : meshes_dir;

    std::vector<dfnf::CloudComparison> results;
    std::string lines;
    const size_t total = selected.size() * outliers.size();
    for (const Selected& chosen : selected) {
      const dfnf::ManifestEntry* entry = &chosen.entry;
      const dfnf::ResultScorer scorer(*entry, chosen.dataset, meshes, params.threads);
      for (double share : outliers) {
        dfnf::Points input = scorer.noisy();
        if (share > 0) dfnf::add_outliers(input, share, outlier_radius * entry->diagonal, dfnf::derive_seed(entry->seed, "outliers", 1));
        const auto start = std::chrono::steady_clock::now();
        spdlog::info("[{}/{}] {} at {:g} % noise{}, {} points", results.size() + 1, total, entry->mesh, 100 * entry->level,
                     share > 0 ? fmt::format(", {:g} % outliers", 100 * share) : "", input.size());
        const auto save = [&](const dfnf::MethodScore& score, const dfnf::Points& points, const dfnf::Normals& normals,
                              const std::vector<uint8_t>* labels) {
          if (save_clouds.empty()) return;
          dfnf::PointCloud cloud;
          cloud.points = points;
          cloud.normals = normals;
          if (labels)
            cloud.set_scalar("label", std::vector<double>(labels->begin(), labels->end()), dfnf::ScalarType::UInt8);
          std::string name = fmt::format("{}_{:g}{}_{}_{}.ply", entry->mesh, entry->level,
                                         share > 0 ? fmt::format("_outliers{:g}", share) : "", score.method, score.protocol);
          std::replace(name.begin(), name.end(), '+', '-');
          std::filesystem::create_directories(save_clouds);
          dfnf::write_point_cloud((std::filesystem::path(save_clouds) / name).string(), cloud);
        };
        dfnf::CloudComparison c = dfnf::compare_methods(scorer, input, models.get(), params,
                                                        [](const std::string& m) { spdlog::debug("  {}", m); }, save);
        c.outliers = share;
        spdlog::info("  done in {:.1f} s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        lines += dfnf::comparison_json(c) + "\n";
        if (!jsonl.empty()) dfnf::write_file_atomically(jsonl, [&](std::ostream& out) { out << lines; });
        results.push_back(std::move(c));
      }
    }

    std::string md = "## " + title + "\n\n";
    if (!note.empty()) md += note + "\n\n";
    std::map<double, std::vector<dfnf::CloudComparison>> by_level;
    for (const auto& c : results) by_level[c.level].push_back(c);
    for (const auto& [level, rows] : by_level) {
      if (by_level.size() > 1 || label_kind == "mesh") md += fmt::format("### At {:g} % noise\n\n", 100 * level);
      md += tables_markdown(rows, tables, label);
    }
    dfnf::write_file_atomically(output, [&](std::ostream& out) { out << md; });
    std::printf("%s", md.c_str());
    spdlog::info("wrote {}", output);
    return dfnf::kExitOk;
  });
}
