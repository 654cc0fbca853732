// dfnf-eval: scores a result cloud against the dataset's ground truth (libdfnf/metrics).
//
//   dfnf-eval --dataset build/datasets/test --mesh fandisk --level 0.01 --result out.ply
//             [--method dfnf] [--json report.json] [--meshes DIR]
//
// Prints a Markdown table row (with --header, the header first) and writes JSON.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "data/dataset_config.h"
#include "io/point_cloud_io.h"
#include "metrics/evaluate_result.h"

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  CLI::App app{"dfnf-eval: normal, position and classification errors of a result cloud"};
  std::string dataset, mesh, result, method = "dfnf", json, meshes;
  double level = 0.01;
  bool header = false, positions_only = false;
  int threads = 0;
  app.add_option("-d,--dataset", dataset, "dataset folder (with manifest.tsv)")->required();
  app.add_option("--mesh", mesh, "mesh name in the manifest")->required();
  app.add_option("--level", level, "noise level in the manifest")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("-r,--result", result, "result cloud, same points in the same order as the noisy cloud")->required();
  app.add_option("--method", method, "name for the report")->capture_default_str();
  app.add_option("--json", json, "write the JSON report here");
  app.add_option("--meshes", meshes, "folder of NAME.off (default: the datasets/get_meshes.sh cache)");
  app.add_flag("--header", header, "print the Markdown header first");
  app.add_flag("--positions-only", positions_only, "ignore the result's normals and labels (to score a noisy input)");
  app.add_option("-j,--threads", threads, "threads, 0 = all cores")->check(dfnf::non_negative());
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  dfnf::exit_on_interrupt();
  threads = dfnf::cap_threads(threads);
  return dfnf::run_main("scoring " + result, [&] {
    const std::string manifest_path = (std::filesystem::path(dataset) / "manifest.tsv").string();
    if (!json.empty())
      dfnf::check_outputs({{json, "--json", {"json"}}}, {{result, "--result"}, {manifest_path, "--dataset"}});
    const auto entries = dfnf::read_manifest(manifest_path);
    const dfnf::ManifestEntry& entry = dfnf::find_manifest_entry(entries, mesh, level, manifest_path);
    dfnf::PointCloud cloud = dfnf::read_point_cloud(result);
    if (positions_only) {
      cloud.normals.clear();
      cloud.scalars.clear();
    }
    const dfnf::EvaluationReport report =
        dfnf::evaluate_result(cloud, entry, dataset, meshes.empty() ? dfnf::default_meshes_dir() : meshes, threads, result);
    if (header) std::printf("%s\n", dfnf::report_markdown_header().c_str());
    std::printf("%s\n", dfnf::report_markdown_row(report, method).c_str());
    const std::string text = dfnf::report_json(report, method);
    if (!json.empty()) dfnf::write_file_atomically(json, [&](std::ostream& out) { out << text << "\n"; });
    else std::printf("%s\n", text.c_str());
    return dfnf::kExitOk;
  });
}
