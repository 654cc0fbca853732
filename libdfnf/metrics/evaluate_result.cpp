#include "metrics/evaluate_result.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "core/rounded.h"
#include "core/threads.h"
#include "data/labeled_cloud_io.h"
#include "geometry/kd_tree.h"
#include "geometry/weld_vertices.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"
#include "metrics/surface_distance.h"
#include "noise/gaussian_noise.h"

namespace dfnf {

namespace fs = std::filesystem;

namespace {

// A procedural shape's mesh lives in the dataset beside its clouds; a split's mesh in the cache.
std::string mesh_file(const std::string& mesh, const std::string& dataset_dir, const std::string& meshes_dir) {
  const fs::path beside = fs::path(dataset_dir) / mesh / "mesh.off";
  return fs::exists(beside) ? beside.string() : (fs::path(meshes_dir) / (mesh + ".off")).string();
}

}  // namespace

ResultScorer::ResultScorer(const ManifestEntry& entry, const std::string& dataset_dir, const std::string& meshes_dir,
                           int threads)
    : entry_(entry), threads_(threads) {
  clean_ = read_point_cloud((fs::path(dataset_dir) / entry.clean).string());
  if (!clean_.has_normals()) throw Error(entry.clean + ": clean samples without normals");
  clean_tree_ = std::make_unique<KdTree>(clean_.points);
  read_labeled_cloud((fs::path(dataset_dir) / entry.noisy).string(), noisy_, labels_);
  mesh_ = read_mesh(mesh_file(entry.mesh, dataset_dir, meshes_dir));
  weld_coincident_vertices(mesh_);
  mesh_.vertices = rotate(mesh_.vertices, entry.rotation);  // into the dataset's (rotated) frame
}

ResultScorer::~ResultScorer() = default;

Normals ResultScorer::surface_normals(const Points& points) const {
  Normals surface(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads_))
  for (long i = 0; i < n; ++i) surface[i] = clean_.normals[clean_tree_->nearest(points[i])];
  return surface;
}

EvaluationReport ResultScorer::score(const Points& points, const Normals* normals, const std::vector<uint8_t>* labels,
                                     bool keeps_order) const {
  EvaluationReport r;
  r.mesh = entry_.mesh;
  r.level = entry_.level;
  r.points = points.size();
  if (keeps_order && points.size() != noisy_.size())
    throw Error(fmt::format("the result has {} points but {} has {}: results must keep every input point, in order",
                            points.size(), entry_.noisy, noisy_.size()));
  r.rmse_e3 = rmse_per_mille(distances_to_mesh(points, mesh_, threads_), entry_.diagonal);
  r.chamfer_e5 = chamfer_e5(points, clean_.points, entry_.diagonal, threads_);
  if (!keeps_order) return r;

  r.has_normals = normals && !normals->empty();
  if (r.has_normals) {
    const std::vector<double> surface_angles = normal_angles(*normals, surface_normals(points));
    r.surface = summarize_normal_error(surface_angles);
    r.surface_feature = summarize_normal_error(surface_angles, &labels_.feature);
    r.source = summarize_normal_error(normal_angles(*normals, clean_.normals));
  }
  if (labels) {
    r.has_labels = true;
    size_t tp = 0, fp = 0, fn = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const bool p = (*labels)[i], t = labels_.feature[i];
      tp += p && t;
      fp += p && !t;
      fn += !p && t;
    }
    r.precision = tp + fp ? static_cast<double>(tp) / (tp + fp) : 0.0;
    r.recall = tp + fn ? static_cast<double>(tp) / (tp + fn) : 0.0;
  }
  return r;
}

EvaluationReport ResultScorer::score(const PointCloud& result) const {
  std::vector<uint8_t> predicted;
  const ScalarField* label = result.find_scalar("label");
  if (label)
    for (float v : label->values) predicted.push_back(v > 0.5f);
  return score(result.points, result.has_normals() ? &result.normals : nullptr, label ? &predicted : nullptr);
}

void ResultScorer::check_result_matches(const Points& points, const std::string& name) const {
  if (points.size() != noisy_.size())
    throw Error(fmt::format("{}: {} points, but {} (mesh {}, level {}) has {}: is it a result of this mesh and level?",
                            name, points.size(), entry_.noisy, entry_.mesh, entry_.level, noisy_.size()));
  std::vector<double> distance(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads_))
  for (long i = 0; i < n; ++i) distance[i] = (points[i] - clean_.points[clean_tree_->nearest(points[i])]).norm();
  std::nth_element(distance.begin(), distance.begin() + n / 2, distance.end());
  const double median = distance[n / 2];
  const double limit = kMaxMedianSpacings * entry_.r_avg + kMaxMedianSigmas * entry_.sigma;
  if (!(median <= limit))
    throw Error(fmt::format("{}: its points lie a median {:.4g} from the clean samples of mesh {} (level {}), above {:.4g} "
                            "({} r_avg + {} sigma): it is not a result of this mesh (check --mesh and --level)",
                            name, median, entry_.mesh, entry_.level, limit, kMaxMedianSpacings, kMaxMedianSigmas));
}

EvaluationReport evaluate_result(const PointCloud& result, const ManifestEntry& entry, const std::string& dataset_dir,
                                 const std::string& meshes_dir, int threads, const std::string& result_name) {
  const ResultScorer scorer(entry, dataset_dir, meshes_dir, threads);
  scorer.check_result_matches(result.points, result_name);
  return scorer.score(result);
}

std::string report_json(const EvaluationReport& r, const std::string& method) {
  auto normals = [](const NormalError& e) {
    return nlohmann::ordered_json{{"msae", rounded(e.msae, 6)},
                                  {"rms_angle_deg", rounded(e.rms_angle_deg, 4)},
                                  {"pgp5", rounded(e.pgp5, 4)},
                                  {"pgp10", rounded(e.pgp10, 4)},
                                  {"points", e.count}};
  };
  nlohmann::ordered_json json = {{"method", method},       {"mesh", r.mesh},
                                 {"level", r.level},       {"points", r.points},
                                 {"rmse_e3", rounded(r.rmse_e3, 6)}, {"chamfer_e5", rounded(r.chamfer_e5, 6)}};
  if (r.has_normals) {
    json["normals_surface_gt"] = normals(r.surface);
    json["normals_source_gt"] = normals(r.source);
    json["normals_surface_gt_feature_points"] = normals(r.surface_feature);
  }
  if (r.has_labels) {
    json["precision"] = rounded(r.precision, 4);
    json["recall"] = rounded(r.recall, 4);
  }
  return json.dump();  // NaN is written as null
}

std::string report_markdown_header() {
  return "| method | mesh | noise | MSAE (surface GT) | MSAE (source GT) | RMS angle (surface) | PGP5 | PGP10 | RMSE ×1e-3 | "
         "Chamfer ×1e-5 | precision | recall |\n|---|---|---|---|---|---|---|---|---|---|---|---|";
}

std::string report_markdown_row(const EvaluationReport& r, const std::string& method) {
  const std::string none = "–";
  return fmt::format("| {} | {} | {:g} % | {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {} | {} |", method, r.mesh, 100 * r.level,
                     r.has_normals ? fmt::format("{:.4f}", r.surface.msae) : none,
                     r.has_normals ? fmt::format("{:.4f}", r.source.msae) : none,
                     r.has_normals ? fmt::format("{:.2f}°", r.surface.rms_angle_deg) : none,
                     r.has_normals ? fmt::format("{:.3f}", r.surface.pgp5) : none,
                     r.has_normals ? fmt::format("{:.3f}", r.surface.pgp10) : none, r.rmse_e3, r.chamfer_e5,
                     r.has_labels ? fmt::format("{:.3f}", r.precision) : none,
                     r.has_labels ? fmt::format("{:.3f}", r.recall) : none);
}

}  // namespace dfnf
