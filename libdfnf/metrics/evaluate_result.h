#pragma once
/// \file
/// Scores a result cloud against the ground truth the dataset builder wrote (DESIGN.md
/// "Metrics"). The result must keep the noisy cloud's point order: row i came from clean
/// sample i.
///   - normals: against the surface GT (the normal of the clean sample nearest to the point's
///     current position) and the source GT (clean sample i, the PCPNet protocol), over all
///     points and over the true feature points;
///   - positions: RMSE to the mesh (×10⁻³, D = 1) and Chamfer distance to the clean samples
///     (×10⁻⁵, D = 1);
///   - classification, when the result has a `label` property: precision (the paper's
///     "accuracy": the share of true feature points in the predicted set) and recall.
#include <string>

#include "core/point_cloud.h"
#include "data/manifest.h"
#include "metrics/normal_error.h"

namespace dfnf {

struct EvaluationReport {
  std::string mesh;
  double level = 0;
  size_t points = 0;
  bool has_normals = false, has_labels = false;
  NormalError surface, source, surface_feature;
  double rmse_e3 = 0, chamfer_e5 = 0;
  double precision = 0, recall = 0;
};

/// `dataset_dir` holds the manifest's files; `meshes_dir` the NAME.off meshes. Throws
/// dfnf::Error naming the file when one is missing, or when the result's point count differs.
EvaluationReport evaluate_result(const PointCloud& result, const ManifestEntry& entry, const std::string& dataset_dir,
                                 const std::string& meshes_dir, int threads = 0);

std::string report_json(const EvaluationReport& report, const std::string& method);
/// "| method | mesh | level | MSAE surface | MSAE source | RMS° | PGP5 | PGP10 | RMSE | Chamfer | precision | recall |"
std::string report_markdown_header();
std::string report_markdown_row(const EvaluationReport& report, const std::string& method);

}  // namespace dfnf
