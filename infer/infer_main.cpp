// dfnf-infer: feature-preserving normals and filtering of a point cloud with trained models.
//
//   dfnf-infer --model models/default --input noisy.xyz --output filtered.ply
//              [--config configs/infer.yaml] [--normals-only] [--iterations 6] [--save-iterations] [--threads N]
//
// The output PLY holds, per input point and in input order: position, normal, the input's own
// scalar properties (colour, intensity, ...) unchanged, then `quality` (float, the classifier's
// ϖ; MeshLab's name for a per-point scalar) and `label` (uchar, 1 = feature point).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "core/command_line.h"
#include "core/error.h"
#include "core/output_path.h"
#include "core/progress_line.h"
#include "core/run_main.h"
#include "core/runtime.h"
#include "core/threads.h"
#include "inference_options.h"
#include "filter/statistical_outliers.h"
#include "geometry/cloud_degeneracy.h"
#include "geometry/orient_normals.h"
#include "geometry/surface_noise.h"
#include "infer/inference_config.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "infer/tiled_filter.h"
#include "io/point_cloud_io.h"
#include "io/text_cloud.h"
#include "nn/torch_runtime.h"
#include "train/distributed.h"

namespace {

// What the output keeps of the input besides its points: its fields, in their order and types
// (dfnf's own fields replace any of the same name), and the scanner's position.
struct CarriedOver {
  std::vector<dfnf::ScalarField> scalars;
  std::optional<dfnf::Vec3> viewpoint;
};

dfnf::PointCloud to_output(const dfnf::Points& points, const dfnf::PassResult& pass, const std::vector<uint8_t>* outlier,
                           const CarriedOver& carried) {
  using dfnf::ScalarType;
  dfnf::PointCloud cloud;
  cloud.points = points;
  cloud.normals = pass.normals;
  cloud.scalars = carried.scalars;
  cloud.viewpoint = carried.viewpoint;
  cloud.set_scalar("quality", pass.scores);
  cloud.set_scalar("label", std::vector<double>(pass.feature.begin(), pass.feature.end()), ScalarType::UInt8);
  if (outlier) cloud.set_scalar("outlier", std::vector<double>(outlier->begin(), outlier->end()), ScalarType::UInt8);
  return cloud;
}

void warn_replaced_fields(const std::string& input, const CarriedOver& carried) {
  for (const char* name : {"quality", "label", "outlier"})
    if (std::any_of(carried.scalars.begin(), carried.scalars.end(), [&](const dfnf::ScalarField& f) { return f.name == name; }))
      spdlog::warn("{}: its property '{}' is replaced by dfnf's in the output", input, name);
}

// OUTPUT_iterK.EXT, the cloud after pass K (--save-iterations).
std::string iteration_path(const std::string& output, int iteration) {
  const std::filesystem::path out(output);
  return (out.parent_path() / (out.stem().string() + "_iter" + std::to_string(iteration) + out.extension().string()))
      .string();
}

// The files a run writes: OUTPUT and, with --save-iterations, one per pass.
std::vector<dfnf::OutputPath> output_paths(const std::string& output, const dfnf::InferenceParams& params,
                                           bool save_iterations) {
  std::vector<dfnf::OutputPath> outputs{{output, "--output", {"ply", "pcd", "xyz"}}};
  const int passes = params.move_points ? params.iterations : 1;
  if (save_iterations)
    for (int k = 1; k <= passes; ++k) outputs.push_back({iteration_path(output, k), "--save-iterations", {"ply", "pcd", "xyz"}});
  return outputs;
}

// The fewest points a run can work with: r_avg's neighbours, and when points move, the noise
// fits' and the update's. Throws dfnf::Error naming the input when the cloud has fewer.
void check_point_count(const std::string& input, size_t points, const dfnf::InferenceParams& params) {
  const size_t normals_only = static_cast<size_t>(params.spacing.k) + 1;
  const size_t filtering =
      std::max({normals_only, static_cast<size_t>(dfnf::SurfaceNoiseParams{}.k) + 1, static_cast<size_t>(params.update.k) + 1});
  const size_t needed = params.move_points ? filtering : normals_only;
  if (points < needed)
    throw dfnf::Error(fmt::format("{}: {} point{}; dfnf-infer needs at least {} to filter a cloud, {} with --normals-only",
                                  input, points, points == 1 ? "" : "s", filtering, normals_only));
}

// The log lines of one pass: its scales and moves, the noise it measured (first pass), why
// filtering stopped, and the tiles' isolated points.
void log_pass(int iteration, int passes, double r_avg, double feature_share, double moved, double noise, int update_k,
              const std::string& stopped, size_t stragglers, const dfnf::InferenceParams& params) {
  spdlog::info("pass {}/{}: r_avg {:.4g}, {:.1f} % feature points, moved {:.3g} (RMS)", iteration, passes, r_avg,
               100.0 * feature_share, moved);
  if (iteration == 1 && params.adaptive && params.move_points)
    spdlog::info("noise about the surface: {:.3g} ({:.2f} r_avg); no point moves further than {:.3g}; the update "
                 "takes {} neighbours",
                 noise, noise / r_avg, params.max_shift * noise, update_k);
  if (!stopped.empty()) spdlog::info("filtering stopped: {}", stopped);
  if (stragglers > 0)
    spdlog::info("{} isolated points (neighbours beyond 4 × their tile's typical reach) were computed from their "
                 "tile's halo",
                 stragglers);
}

// The closing table: seconds per stage, the peak memory, the output written.
void print_stage_times(const dfnf::StageTimes& times, double total, const char* whose, const std::string& output,
                       size_t points) {
  std::printf("\nstage%-12sseconds\n", whose);
  std::printf("r_avg + kd-tree  %7.2f\nclassify         %7.2f\nperturb          %7.2f\nnormals          %7.2f\n"
              "  of it voting   %7.2f\nposition update  %7.2f\ntotal            %7.2f\n",
              times.spacing, times.classify, times.perturb, times.normals, times.voting, times.update, total);
  std::printf("peak memory      %7.0f MiB%s\nwrote %s (%zu points)\n", dfnf::process_status_mib("VmHWM"),
              *whose ? " (rank 0)" : "", output.c_str(), points);
}

// --orient auto: toward the scanner where the input gives its position, else mst.
void resolve_orient(dfnf::OrientParams& orient, const CarriedOver& carried) {
  if (orient.method != "auto") return;
  const std::optional<dfnf::Vec3>& view = carried.viewpoint;
  orient.method = view ? fmt::format("viewpoint:{},{},{}", view->x(), view->y(), view->z()) : "mst";
}

// Ranks wait this long for the slowest one at each step of a tiled run (a tile's networks, or
// rank 0 reading a large input).
constexpr double kCollectiveTimeout = 24 * 3600.0;

// Shares of a tiled pass, by stage, for the progress line's fraction and ETA (the networks'
// stages dominate).
double stage_begin(const std::string& stage, double* width) {
  static const std::pair<const char*, double> shares[] = {{"spacing", 0.03}, {"classify", 0.30}, {"normals", 0.50},
                                                          {"voting", 0.07},  {"noise", 0.02},    {"sheet noise", 0.02},
                                                          {"update", 0.06}};
  double begin = 0;
  for (const auto& [name, share] : shares) {
    if (stage == name) {
      *width = share;
      return begin;
    }
    begin += share;
  }
  *width = 0;
  return begin;
}

// Writes the tiles' cloud to `path` chunk by chunk, in input order, with the input's carried
// fields; `orient` given: each chunk's normals oriented by it (a viewpoint; mst runs on the tiles).
void write_tiles(const dfnf::TiledFilter& filter, const std::string& path, const CarriedOver& carried,
                 const dfnf::OrientParams* orient, const dfnf::CloudWriteOptions& write_options, bool with_outliers) {
  dfnf::PointCloud rows;
  dfnf::PassResult part;
  std::vector<uint8_t> outlier;
  CarriedOver slice;
  dfnf::write_point_cloud_in_chunks(
      path, filter.size(),
      [&](size_t first, size_t count) -> const dfnf::PointCloud& {
        dfnf::Points points;
        filter.read_rows(first, count, points, part.normals, part.scores, part.feature, &outlier);
        slice.viewpoint = carried.viewpoint;
        slice.scalars.resize(carried.scalars.size());
        for (size_t f = 0; f < carried.scalars.size(); ++f) {
          const dfnf::ScalarField& whole = carried.scalars[f];
          const auto begin = whole.values.begin() + static_cast<std::ptrdiff_t>(first);
          slice.scalars[f].name = whole.name;
          slice.scalars[f].type = whole.type;
          slice.scalars[f].values.assign(begin, begin + static_cast<std::ptrdiff_t>(count));
        }
        rows = to_output(points, part, with_outliers ? &outlier : nullptr, slice);
        if (orient) dfnf::orient_normals(rows.points, rows.normals, *orient);
        return rows;
      },
      write_options);
}

// dfnf-infer over tiles (infer/tiled_filter.h), on one process or on every rank of the group:
// rank 0 reads the input and writes the output chunk by chunk; every rank runs its tiles.
int run_tiled(dfnf::Distributed& group, const dfnf::TiledRunParams& tiled, const std::string& model_dir,
              const std::string& input, const std::string& output, const dfnf::CloudReadOptions& read_options,
              const dfnf::CloudWriteOptions& write_options, const dfnf::InferenceParams& params, dfnf::OrientParams orient,
              bool save_iterations, bool flag_outliers) {
  const bool main_rank = group.is_main();
  if (main_rank) {
    std::vector<dfnf::OutputPath> outputs = output_paths(output, params, save_iterations);
    outputs.push_back({tiled.folder, "--tiles", {}, true});
    dfnf::check_outputs(outputs, {{input, "--input"}});
  }
  dfnf::configure_torch_runtime(params.threads);
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_since_start = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  dfnf::ProgressLine progress("dfnf-infer");
  CarriedOver carried;
  dfnf::Points cloud;
  if (main_rank) {
    progress.update(0, "reading " + input, -1);
    dfnf::PointCloud input_cloud = dfnf::read_point_cloud(input, read_options);
    cloud = std::move(input_cloud.points);
    carried = {std::move(input_cloud.scalars), input_cloud.viewpoint};
  }
  resolve_orient(orient, carried);
  dfnf::TiledFilter filter(group, tiled, params);
  if (main_rank) {
    check_point_count(input, cloud.size(), params);
    spdlog::info("{}: {} points; models from {}", input, cloud.size(), model_dir);
    warn_replaced_fields(input, carried);
    if (const std::string warning = dfnf::degeneracy_warning(dfnf::detect_degeneracy(cloud), input, cloud.size());
        !warning.empty())
      spdlog::warn("{}", warning);
  }
  filter.load(cloud);
  dfnf::Points().swap(cloud);  // the tiles hold it now, before the models take their memory
  if (flag_outliers) {
    if (main_rank) progress.update(0, "flagging outliers", -1);
    dfnf::OutlierParams op;
    op.threads = params.threads;
    const size_t flagged = filter.exclude_outliers(op);
    progress.clear();
    if (main_rank) spdlog::info("--outliers: {} points flagged; they stay out of every neighbourhood", flagged);
  }
  if (main_rank) progress.update(0, "loading the models", -1);
  dfnf::ModelSet models = dfnf::load_model_set(model_dir);
  progress.clear();
  if (main_rank)
    spdlog::info("{} tiles of at most {} points in {}, on {} rank{}; normals oriented by {}", filter.tiles(),
                 tiled.tile_points, tiled.folder, group.world_size(), group.world_size() > 1 ? "s" : "", orient.method);
  const int passes = params.move_points ? params.iterations : 1;
  const double setup = seconds_since_start();
  filter.run(
      models,
      [&](int iteration, const dfnf::TiledPassSummary& pass) {
        if (main_rank) {
          progress.clear();
          log_pass(iteration, passes, pass.r_avg, static_cast<double>(pass.features) / pass.points, pass.moved,
                   pass.noise, pass.update_k, pass.stopped, pass.stragglers, params);
          spdlog::info("largest tile with its halo: {} points", pass.largest_tile);
          if (save_iterations)
            write_tiles(filter, iteration_path(output, iteration), carried, nullptr, write_options, flag_outliers);
        }
        if (save_iterations) group.barrier();  // no rank rewrites a tile's columns before rank 0 has read them
      },
      [&](int pass, int planned, const char* stage, size_t tile, size_t tiles) {
        if (!main_rank) return;
        double width = 0;
        const double begin = stage_begin(stage, &width);
        const double done = (pass - 1 + begin + width * static_cast<double>(tile) / std::max<size_t>(tiles, 1)) / planned;
        const double spent = seconds_since_start() - setup;
        const double eta = done > 0 ? spent * (1 - done) / done : -1;
        progress.update(std::min(done, 1.0),
                        fmt::format("pass {}/{}{}: {}, tile {}/{}", pass, planned,
                                    pass == planned && params.move_points ? " (final normals)" : "", stage,
                                    std::min(tile + 1, tiles), tiles),
                        eta);
      });
  size_t unoriented = 0;
  // Rank 0 alone knows whether the input gives the scanner's position: its choice holds for all.
  const bool by_tree = group.sum(main_rank && orient.method == "mst" ? 1.0 : 0.0) > 0;
  if (by_tree) unoriented = filter.orient_by_tree(orient.k);
  if (!main_rank) return dfnf::kExitOk;
  progress.finish(fmt::format("done in {:.1f} s", seconds_since_start()));
  if (unoriented > 0) spdlog::warn("--orient mst: {} points were not reached and keep their sign", unoriented);
  write_tiles(filter, output, carried, by_tree ? nullptr : &orient, write_options, flag_outliers);
  print_stage_times(filter.times(), seconds_since_start(), " (rank 0)", output, filter.size());
  return dfnf::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  if (dfnf::refuse_low_address_space("dfnf-infer")) return dfnf::kExitError;
  CLI::App app{"dfnf-infer: feature-preserving normal estimation and point cloud filtering"};
  std::string model_dir = dfnf::default_model_folder(), input, output;
  dfnf::InferenceOptions inference;
  dfnf::InferenceParams params;
  try {
    params = inference.preload(argc, argv);
  } catch (const dfnf::Error& e) {
    std::fprintf(stderr, "dfnf-infer: %s\n", e.what());
    return dfnf::kExitError;  // a config file is input: exit 1, as for every binary
  }
  bool normals_only = false, save_iterations = false;
  app.add_option("-m,--model", model_dir,
                 "folder with classifier/, feature/, nonfeature/ best.pt (default: $DFNF_MODELS, else ./models/default, "
                 "else the shipped models beside the binary)")
      ->capture_default_str();
  app.add_option("-i,--input", input, std::string("noisy cloud (") + dfnf::kReadableCloudExtensions + ")")->required();
  dfnf::CloudReadOptions read_options;
  app.add_option("--columns", read_options.columns,
                 "text input: what each column holds, e.g. x,y,z,i,r,g,b (x y z, nx ny nz, r g b, i, _ = skip, "
                 "other names are kept as fields)");
  app.add_option("-o,--output", output, "result (.ply or .pcd with every field, .xyz for positions and normals only)")
      ->required();
  std::string precision = "auto";
  app.add_option("--precision", precision,
                 "coordinates and normals as double or float (auto: double, but float in .pcd, as PCL's point types hold)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "double", "float"}));
  app.add_flag("--normals-only", normals_only, "estimate normals in one pass, without moving points");
  inference.add_to(app, params,
                   "kappa: classify/normals/update passes; given here, exactly this many (by default at most this many, "
                   "stopping when a pass moves the points by less than the noise calls for)");
  app.add_flag("--save-iterations", save_iterations, "also write OUTPUT_iterK.ply after each pass");
  dfnf::OrientParams orient;
  orient.method = "auto";
  app.add_option("--orient", orient.method,
                 "orient the output normals: auto (toward the scanner when the input gives its position, else mst), "
                 "mst, viewpoint:x,y,z or none")
      ->capture_default_str();
  bool flag_outliers = false;
  app.add_flag("--outliers", flag_outliers,
               "flag statistical outliers first (property 'outlier'): they stay out of every neighbourhood, "
               "then move onto the filtered surface; none is dropped");
  app.add_option("-j,--threads", params.threads, "threads, 0 = all cores")->capture_default_str()->check(dfnf::non_negative());
  dfnf::TiledRunParams tiled;
  tiled.tile_points = 0;
  app.add_option("--tile-points", tiled.tile_points,
                 "hold the cloud in spatial tiles of at most this many points, one at a time, so that memory is bounded "
                 "by the tile (0 = the whole cloud at once; with WORLD_SIZE > 1, 500000)")
      ->capture_default_str();
  app.add_option("--tiles", tiled.folder,
                 "the tiles' folder, shared by every rank, removed at the end (default: OUTPUT.tiles)");
  if (const int code = dfnf::parse_command_line(app, argc, argv); code >= 0) return code;
  try {  // malformed option values are usage errors, found before any work
    if (orient.method != "auto") dfnf::check_orient_method(orient.method);
    dfnf::check_column_map(read_options.columns);
    if (tiled.tile_points != 0 && tiled.tile_points < dfnf::kMinimumTilePoints)
      throw dfnf::Error(fmt::format("--tile-points: at least {}, or 0 for the whole cloud, not {}", dfnf::kMinimumTilePoints,
                                    tiled.tile_points));
  } catch (const dfnf::Error& e) {
    std::fprintf(stderr, "dfnf-infer: %s\nRun with --help for more information.\n", e.what());
    return dfnf::kExitUsage;
  }
  dfnf::exit_on_interrupt();
  params.threads = dfnf::cap_threads(params.threads);
  if (normals_only) params.move_points = false;
  inference.apply(app, params);
  dfnf::CloudWriteOptions write_options;
  write_options.precision = precision == "float"    ? dfnf::CoordinatePrecision::Float
                  : precision == "double" ? dfnf::CoordinatePrecision::Double
                                          : dfnf::CoordinatePrecision::Default;

  return dfnf::run_main("filtering " + input, [&] {
    std::unique_ptr<dfnf::Distributed> group = dfnf::Distributed::from_environment(kCollectiveTimeout);
    if (group->world_size() > 1 && tiled.tile_points == 0) tiled.tile_points = 500000;
    if (tiled.tile_points > 0) {
      if (tiled.folder.empty()) tiled.folder = output + ".tiles";
      return run_tiled(*group, tiled, model_dir, input, output, read_options, write_options, params, orient,
                       save_iterations, flag_outliers);
    }
    const int passes = params.move_points ? params.iterations : 1;
    dfnf::check_outputs(output_paths(output, params, save_iterations), {{input, "--input"}});
    dfnf::configure_torch_runtime(params.threads);
    const auto start = std::chrono::steady_clock::now();
    dfnf::ProgressLine progress("dfnf-infer");
    progress.update(0, "reading " + input, -1);
    dfnf::PointCloud input_cloud = dfnf::read_point_cloud(input, read_options);
    progress.update(0, "loading the models", -1);
    dfnf::ModelSet models = dfnf::load_model_set(model_dir);
    progress.clear();
    dfnf::Points cloud = std::move(input_cloud.points);
    const CarriedOver carried{std::move(input_cloud.scalars), input_cloud.viewpoint};
    resolve_orient(orient, carried);
    spdlog::info("{}: {} points; models from {}", input, cloud.size(), model_dir);
    warn_replaced_fields(input, carried);
    spdlog::info("normals oriented by {}", orient.method);
    const dfnf::Degeneracy degeneracy = dfnf::detect_degeneracy(cloud);
    if (const std::string warning = dfnf::degeneracy_warning(degeneracy, input, cloud.size()); !warning.empty())
      spdlog::warn("{}", warning);
    if (degeneracy == dfnf::Degeneracy::Coplanar) {  // the exact answer, without the networks' bias
      dfnf::PassResult flat;
      flat.normals.assign(cloud.size(), dfnf::plane_normal(cloud));
      flat.scores.assign(cloud.size(), 0.0f);
      flat.feature.assign(cloud.size(), 0);
      dfnf::PointCloud result = to_output(cloud, flat, nullptr, carried);
      dfnf::orient_normals(result.points, result.normals, orient);
      dfnf::write_point_cloud(output, result, write_options);
      std::printf("wrote %s (%zu points, unmoved, with the plane's normal)\n", output.c_str(), result.size());
      return dfnf::kExitOk;
    }
    check_point_count(input, cloud.size(), params);  // a plane of any size has its answer above
    std::vector<uint8_t> outlier(cloud.size(), 0);
    if (flag_outliers) {
      dfnf::OutlierParams op;
      op.threads = params.threads;
      outlier = dfnf::flag_statistical_outliers(cloud, op);
      spdlog::info("--outliers: {} points flagged; they stay out of every neighbourhood",
                   std::count(outlier.begin(), outlier.end(), 1));
    }
    const std::vector<uint8_t>* flags = flag_outliers ? &outlier : nullptr;
    dfnf::StageTimes times;
    const auto seconds_since_start = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const double setup = seconds_since_start();  // reading, models: not part of the passes' rate
    const auto on_progress = [&](int pass, int planned, const char* stage, double fraction) {
      const double done = (pass - 1 + fraction) / planned, spent = seconds_since_start() - setup;
      const double eta = done > 0 ? spent * (1 - done) / done : -1;
      progress.update(done, fmt::format("pass {}/{}{}: {}", pass, planned, pass == planned && params.move_points ? " (final normals)" : "",
                                        stage),
                      eta);
    };
    const dfnf::PassResult last = dfnf::filter_point_cloud_excluding(
        cloud, outlier, models, params,
        [&](int iteration, const dfnf::Points& points, const dfnf::PassResult& pass) {
          size_t features = 0;
          for (uint8_t f : pass.feature) features += f;
          progress.clear();  // log lines never run over the progress line
          log_pass(iteration, passes, pass.r_avg, static_cast<double>(features) / points.size(), pass.moved, pass.noise,
                   pass.update_k, pass.stopped, 0, params);
          if (save_iterations)
            dfnf::write_point_cloud(iteration_path(output, iteration), to_output(points, pass, flags, carried), write_options);
        },
        &times, on_progress);
    progress.finish(fmt::format("done in {:.1f} s", seconds_since_start()));
    dfnf::PointCloud result = to_output(cloud, last, flags, carried);
    if (const size_t left = dfnf::orient_normals(result.points, result.normals, orient))
      spdlog::warn("--orient {}: {} points were not reached and keep their sign", orient.method, left);
    dfnf::write_point_cloud(output, result, write_options);
    print_stage_times(times, seconds_since_start(), "", output, result.size());
    return dfnf::kExitOk;
  });
}
