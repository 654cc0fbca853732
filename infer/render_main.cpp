// dfnf-render: pictures of point clouds, one panel per input, side by side, from one fixed
// camera (libdfnf/render).
//
//   dfnf-render --input noisy.ply --title "noisy input" --input out.ply --title dfnf -o panels.png
//               [--color shade|features|score|error] [--dataset DIR --mesh NAME --level 0.01] [--max-error 30]
//   dfnf-render --input out.ply --color error ... -o coloured.ply
//
// -o NAME.ply writes the one input cloud instead, with the colour map (features, score or error) as
// uchar red, green and blue per point, to open in MeshLab or CloudCompare.
// shade: grey, lit by each cloud's normals (PCA normals, k = 20, when a cloud has none);
// features: the same, with the `label` = 1 points (dfnf's feature points) in red;
// score: the classifier's score ϖ (dfnf-infer's `quality` field, 0 to 1) as a heat map;
// error: the angle between each point's normal and its surface-GT normal (the dataset's clean
// samples), as a heat map with a colour bar.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "baselines/normal_baselines.h"
#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/run_main.h"
#include "data/dataset_config.h"
#include "io/point_cloud_io.h"
#include "metrics/evaluate_result.h"
#include "metrics/normal_error.h"
#include "render/color_map.h"
#include "render/point_renderer.h"

namespace {

std::vector<dfnf::Rgb> colors_for(const dfnf::PointCloud& cloud, const std::string& mode, const dfnf::ResultScorer* scorer,
                                  double max_error_deg, std::string& caption_suffix) {
  std::vector<dfnf::Rgb> colors(cloud.size(), dfnf::Rgb{176, 190, 212});
  if (mode == "features") {
    const dfnf::ScalarField* label = cloud.find_scalar("label");
    size_t count = 0;
    if (label)
      for (size_t i = 0; i < cloud.size(); ++i)
        if (label->values[i] > 0.5f) {
          colors[i] = {220, 40, 40};
          ++count;
        }
    caption_suffix = label ? fmt::format(" ({:.0f} % red)", 100.0 * count / cloud.size()) : "";
  } else if (mode == "score") {
    const dfnf::ScalarField* quality = cloud.find_scalar("quality");
    if (!quality) throw dfnf::Error("--color score needs the 'quality' field that dfnf-infer writes (the feature score)");
    double sum = 0;
    for (size_t i = 0; i < cloud.size(); ++i) {
      colors[i] = dfnf::heat_color(quality->values[i]);
      sum += quality->values[i];
    }
    caption_suffix = fmt::format(" (mean score {:.2f})", cloud.size() ? sum / cloud.size() : 0.0);
  } else if (mode == "error") {
    if (!scorer) throw dfnf::Error("--color error needs --dataset, --mesh and --level for the ground truth");
    if (!cloud.has_normals()) throw dfnf::Error("--color error needs normals in every input");
    const std::vector<double> angles = dfnf::normal_angles(cloud.normals, scorer->surface_normals(cloud.points));
    for (size_t i = 0; i < cloud.size(); ++i) colors[i] = dfnf::heat_color(angles[i] * 180 / M_PI / max_error_deg);
    caption_suffix = fmt::format(" (RMS {:.1f} deg)", dfnf::summarize_normal_error(angles).rms_angle_deg);
  } else if (mode != "shade") {
    throw dfnf::Error("--color must be shade, features, score or error, not '" + mode + "'");
  }
  return colors;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dfnf-render: point clouds as shaded splats, side by side, as PNG; or one cloud coloured, as PLY"};
  std::vector<std::string> inputs, titles;
  std::string output, mode = "shade", dataset, mesh, meshes_dir;
  double level = 0.01, max_error = 30;
  int size = 420;
  std::vector<double> from{1.0, 0.8, 1.4};
  bool pca_shading = false;
  app.add_flag("--pca-shading", pca_shading, "shade every cloud by its PCA normals (k = 20), ignoring stored normals");
  app.add_option("-i,--input", inputs, "clouds (.ply, .xyz, ...), one panel each")->required();
  app.add_option("-t,--title", titles, "a caption per input (default: the file name)");
  app.add_option("-o,--output", output, "PNG to write, or PLY: the one input with the colours as red, green, blue")
      ->required();
  app.add_option("--color", mode, "shade, features (label = 1 in red), score (the quality field as a heat map) or error")->capture_default_str();
  app.add_option("--dataset", dataset, "dataset folder, for --color error");
  app.add_option("--mesh", mesh, "mesh name in the dataset");
  app.add_option("--level", level, "noise level in the dataset")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app.add_option("--meshes", meshes_dir, "folder of NAME.off (default: the datasets/get_meshes.sh cache)");
  app.add_option("--max-error", max_error, "degrees at the top of the colour bar")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 180.0));
  app.add_option("--size", size, "pixels per panel side")->capture_default_str()->check(CLI::Range(16, 8192));
  app.add_option("--from", from, "view direction x,y,z (toward the viewer)")->expected(3)->delimiter(',');
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  dfnf::exit_on_interrupt();
  return dfnf::run_main("rendering " + output, [&] {
    std::vector<dfnf::InputPath> input_paths;
    for (const std::string& path : inputs) input_paths.push_back({path, "--input"});
    dfnf::check_outputs({{output, "--output", {"png", "ply"}}}, input_paths);
    const bool coloured_cloud = std::filesystem::path(output).extension() == ".ply";
    if (coloured_cloud && inputs.size() != 1)
      throw dfnf::Error(fmt::format("-o {}: a coloured PLY takes one --input, not {}", output, inputs.size()));
    if (coloured_cloud && mode == "shade")
      throw dfnf::Error(fmt::format("-o {}: a coloured PLY needs --color features, score or error; with shade every point "
                                    "would be the same grey, and a viewer shades the points itself",
                                    output));
    if (!titles.empty() && titles.size() != inputs.size())
      throw dfnf::Error(fmt::format("{} titles for {} inputs: give one --title per --input", titles.size(), inputs.size()));
    std::unique_ptr<dfnf::ResultScorer> scorer;
    if (!dataset.empty()) {
      const std::string manifest = (std::filesystem::path(dataset) / "manifest.tsv").string();
      const auto entries = dfnf::read_manifest(manifest);
      scorer = std::make_unique<dfnf::ResultScorer>(dfnf::find_manifest_entry(entries, mesh, level, manifest), dataset,
                                                    meshes_dir.empty() ? dfnf::default_meshes_dir() : meshes_dir);
    }
    std::vector<dfnf::PointCloud> clouds;
    for (const std::string& path : inputs) clouds.push_back(dfnf::read_point_cloud(path));
    if (coloured_cloud) {
      dfnf::PointCloud& cloud = clouds.front();
      std::string suffix;
      const auto colors = colors_for(cloud, mode, scorer.get(), max_error, suffix);
      std::vector<double> channel[3];
      for (const dfnf::Rgb& c : colors) {
        channel[0].push_back(c.r);
        channel[1].push_back(c.g);
        channel[2].push_back(c.b);
      }
      const char* names[3] = {"red", "green", "blue"};
      for (int k = 0; k < 3; ++k) cloud.set_scalar(names[k], std::move(channel[k]), dfnf::ScalarType::UInt8);
      dfnf::write_point_cloud(output, cloud);
      std::printf("wrote %s (%zu points coloured by %s%s)\n", output.c_str(), cloud.size(), mode.c_str(), suffix.c_str());
      return dfnf::kExitOk;
    }
    const dfnf::View view = dfnf::frame_points(clouds.front().points, dfnf::Vec3(from[0], from[1], from[2]));
    dfnf::RenderParams params;
    params.width = params.height = size;
    std::vector<dfnf::Canvas> panels;
    std::vector<std::string> captions;
    for (size_t k = 0; k < clouds.size(); ++k) {
      dfnf::PointCloud& cloud = clouds[k];
      std::string suffix;
      const auto colors = colors_for(cloud, mode, scorer.get(), max_error, suffix);
      const dfnf::Normals shading =
          cloud.has_normals() && !pca_shading ? cloud.normals : dfnf::pca_normals(cloud.points, {20});
      panels.push_back(dfnf::render_points(cloud.points, shading, colors, view, params));
      captions.push_back((titles.empty() ? std::filesystem::path(inputs[k]).stem().string() : titles[k]) + suffix);
    }
    dfnf::Canvas figure = dfnf::side_by_side(panels, captions);
    if (mode == "error" || mode == "score") {  // room for the colour bar on the right
      dfnf::Canvas framed(figure.width() + 150, figure.height());
      for (int y = 0; y < figure.height(); ++y)
        for (int x = 0; x < figure.width(); ++x) framed.set(x, y, figure.get(x, y));
      const bool error = mode == "error";
      dfnf::draw_color_bar(framed, figure.width() + 20, 70, 24, figure.height() - 120, "0",
                           error ? fmt::format("{:g}", max_error) : "1", error ? "deg" : "score");
      figure = std::move(framed);
    }
    figure.save_png(output);
    std::printf("wrote %s (%d x %d)\n", output.c_str(), figure.width(), figure.height());
    return dfnf::kExitOk;
  });
}
