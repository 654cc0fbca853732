#pragma once
/// \file
/// Scores a result cloud against the ground truth the dataset builder wrote (docs/evaluation.md,
/// "Metrics"). The result must keep the noisy cloud's point order: row i came from clean
/// sample i.
///   - normals: against the surface GT (the normal of the clean sample nearest to the point's
///     current position) and the source GT (clean sample i, the PCPNet protocol), over all
///     points and over the true feature points;
///   - positions: RMSE to the mesh (×10⁻³, D = 1) and Chamfer distance to the clean samples
///     (×10⁻⁵, D = 1);
///   - classification, when the result has a `label` property: precision (the paper's
///     "accuracy": the share of true feature points in the predicted set) and recall.
#include <memory>
#include <string>

#include "core/point_cloud.h"
#include "core/triangle_mesh.h"
#include "data/manifest.h"
#include "ground_truth/point_labels.h"
#include "metrics/normal_error.h"

namespace dfnf {

class KdTree;

struct EvaluationReport {
  std::string mesh;
  double level = 0;
  size_t points = 0;
  bool has_normals = false, has_labels = false;
  NormalError surface, source, surface_feature;
  double rmse_e3 = 0, chamfer_e5 = 0;
  double precision = 0, recall = 0;
};

/// The ground truth of one manifest entry, loaded once and scored against many times.
class ResultScorer {
 public:
  /// `dataset_dir` holds the manifest's files; the mesh is `dataset_dir`/NAME/mesh.off where
  /// dfnf-dataset wrote it (a procedural shape), else `meshes_dir`/NAME.off. Throws
  /// dfnf::Error naming the file when one is missing or malformed.
  ResultScorer(const ManifestEntry& entry, const std::string& dataset_dir, const std::string& meshes_dir, int threads = 0);
  ~ResultScorer();

  /// `normals` and `labels` (1 = predicted feature point) may be null. Normal and label
  /// metrics need the input's order; with `keeps_order` false (WLOP) only the position
  /// metrics are computed. Throws dfnf::Error when an ordered result's size differs.
  EvaluationReport score(const Points& points, const Normals* normals = nullptr, const std::vector<uint8_t>* labels = nullptr,
                         bool keeps_order = true) const;
  /// A cloud with optional normals and a `label` property.
  EvaluationReport score(const PointCloud& result) const;

  /// Checks that `points` (a result read from `name`) belongs to this entry before it is scored,
  /// so that a result of another mesh or level is not scored without a word: it must have as
  /// many points as the noisy cloud, and the median distance of its points to the nearest clean
  /// sample must stay below kMaxMedianSpacings × r_avg + kMaxMedianSigmas × σ (a filtered or a
  /// noisy cloud of this mesh lies well inside: on the tiny dataset at 1500 points the noisy
  /// tetrahedron's median is 0.020 against a limit of 0.123, while the dragknob's cloud scored as
  /// the tetrahedron lies a median 0.26 away).
  /// Throws dfnf::Error naming `name`, the manifest entry and the numbers.
  void check_result_matches(const Points& points, const std::string& name) const;
  static constexpr double kMaxMedianSpacings = 2, kMaxMedianSigmas = 2;

  /// The surface-GT normal at each position: the oracle's normals.
  Normals surface_normals(const Points& points) const;

  const ManifestEntry& entry() const { return entry_; }
  const Points& noisy() const { return noisy_; }
  const PointCloud& clean() const { return clean_; }
  const PointLabels& labels() const { return labels_; }
  /// The welded mesh, in the dataset's (rotated) frame.
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  ManifestEntry entry_;
  PointCloud clean_;
  std::unique_ptr<KdTree> clean_tree_;
  Points noisy_;
  PointLabels labels_;
  TriangleMesh mesh_;
  int threads_ = 0;
};

/// One-shot form of ResultScorer::score, after ResultScorer::check_result_matches (`result_name`
/// names the result in its messages).
EvaluationReport evaluate_result(const PointCloud& result, const ManifestEntry& entry, const std::string& dataset_dir,
                                 const std::string& meshes_dir, int threads = 0,
                                 const std::string& result_name = "the result");

std::string report_json(const EvaluationReport& report, const std::string& method);
/// "| method | mesh | level | MSAE surface | MSAE source | RMS° | PGP5 | PGP10 | RMSE | Chamfer | precision | recall |"
std::string report_markdown_header();
std::string report_markdown_row(const EvaluationReport& report, const std::string& method);

}  // namespace dfnf
