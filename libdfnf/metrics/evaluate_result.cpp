#include "metrics/evaluate_result.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.h"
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

EvaluationReport evaluate_result(const PointCloud& result, const ManifestEntry& entry, const std::string& dataset_dir,
                                 const std::string& meshes_dir, int threads) {
  EvaluationReport r;
  r.mesh = entry.mesh;
  r.level = entry.level;
  r.points = result.size();
  const PointCloud clean = read_point_cloud((fs::path(dataset_dir) / entry.clean).string());
  Points noisy;
  PointLabels labels;
  read_labeled_cloud((fs::path(dataset_dir) / entry.noisy).string(), noisy, labels);
  if (result.size() != noisy.size())
    throw Error(fmt::format("the result has {} points but {} has {}: results must keep every input point, in order",
                            result.size(), entry.noisy, noisy.size()));
  if (!clean.has_normals()) throw Error(entry.clean + ": clean samples without normals");

  TriangleMesh mesh = read_mesh((fs::path(meshes_dir) / (entry.mesh + ".off")).string());
  weld_coincident_vertices(mesh);
  mesh.vertices = rotate(mesh.vertices, entry.rotation);  // into the dataset's (rotated) frame
  r.rmse_e3 = rmse_per_mille(distances_to_mesh(result.points, mesh, threads), entry.diagonal);
  r.chamfer_e5 = chamfer_e5(result.points, clean.points, entry.diagonal, threads);

  r.has_normals = result.has_normals();
  if (r.has_normals) {
    const KdTree tree(clean.points);
    Normals surface(result.size());
    const long n = static_cast<long>(result.size());
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
    for (long i = 0; i < n; ++i) surface[i] = clean.normals[tree.nearest(result.points[i])];
    const std::vector<double> surface_angles = normal_angles(result.normals, surface);
    r.surface = summarize_normal_error(surface_angles);
    r.surface_feature = summarize_normal_error(surface_angles, &labels.feature);
    r.source = summarize_normal_error(normal_angles(result.normals, clean.normals));
  }
  if (const ScalarField* predicted = result.find_scalar("label")) {
    r.has_labels = true;
    size_t tp = 0, fp = 0, fn = 0;
    for (size_t i = 0; i < result.size(); ++i) {
      const bool p = predicted->values[i] > 0.5f, t = labels.feature[i];
      tp += p && t;
      fp += p && !t;
      fn += !p && t;
    }
    r.precision = tp + fp ? static_cast<double>(tp) / (tp + fp) : 0.0;
    r.recall = tp + fn ? static_cast<double>(tp) / (tp + fn) : 0.0;
  }
  return r;
}

std::string report_json(const EvaluationReport& r, const std::string& method) {
  auto normals = [](const NormalError& e) {
    return fmt::format("{{\"msae\": {:.6g}, \"rms_angle_deg\": {:.4g}, \"pgp5\": {:.4f}, \"pgp10\": {:.4f}, \"points\": {}}}",
                       e.msae, e.rms_angle_deg, e.pgp5, e.pgp10, e.count);
  };
  std::string json = fmt::format("{{\"method\": \"{}\", \"mesh\": \"{}\", \"level\": {}, \"points\": {}, \"rmse_e3\": {:.6g}, "
                                 "\"chamfer_e5\": {:.6g}",
                                 method, r.mesh, r.level, r.points, r.rmse_e3, r.chamfer_e5);
  if (r.has_normals)
    json += fmt::format(", \"normals_surface_gt\": {}, \"normals_source_gt\": {}, \"normals_surface_gt_feature_points\": {}",
                        normals(r.surface), normals(r.source), normals(r.surface_feature));
  if (r.has_labels) json += fmt::format(", \"precision\": {:.4f}, \"recall\": {:.4f}", r.precision, r.recall);
  return json + "}";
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
