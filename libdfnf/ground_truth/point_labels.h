#pragma once
/// \file
/// Training labels of every noisy point (paper §4, "Training labels"; docs/method.md,
/// "Ground truth").
///
/// For noisy point p with patch χ = the noisy points within r = patch_radius·r_avg:
///   - feature:   ‖p − g‖ < r_f = feature_band·r_avg for some g ∈ Ψ (the paper's ∀ means ∃);
///   - normal:    the GT normal of the clean sample nearest to p ("surface GT");
///   - n1, n2:    feature points only, by pair_rule:
///                  across (default): the point's own surface-GT normal, and of the clean
///                  samples within across_radius·r_avg of p the normal at the largest
///                  unoriented angle from it: the face across the nearest crease;
///                  widest (the paper's reading): of the surface-GT normals of χ, the pair with
///                  the largest unoriented angle. Near a corner or on a curved face it can leave
///                  out the point's own face;
///                Normals are unoriented, so a thin plate's two sides count as parallel, not as
///                180° apart;
///   - ω1, ω2:    paper Eq. (weights): Σ_{p_i∈χ} softmax over the two planes through p of
///                −d(p_i, P_k)²/σ_f², with σ_f = sigma_f·r_avg; the larger goes first (dominant);
///   - θ:         angle between n1 and n2 (0 for non-feature points), in radians;
///   - g:         g(θ) = exp(1 − (cos θ / cos 30°)²), the classifier's loss weight;
///   - balance:   a feature point with |ω1 − ω2| / (ω1 + ω2) < balance_threshold. Its dominant
///                normal is ill-defined, so the feature net does not train on it.
/// Non-feature points have n1 = n2 = normal, ω1 = 1, ω2 = 0 (their patches are not searched).
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "ground_truth/sample_mesh.h"

namespace dfnf {

class KdTree;

/// How a feature point's pair (n1, n2) is chosen (see compute_point_labels).
enum class PairRule { Across, Widest };

/// "across" or "widest"; throws dfnf::Error naming `where` for anything else.
PairRule parse_pair_rule(const std::string& name, const std::string& where);
std::string pair_rule_name(PairRule rule);

struct LabelParams {
  PairRule pair_rule = PairRule::Across;
  double across_radius = 3.0;      ///< × r_avg: PairRule::Across searches the clean samples this near p
  double patch_radius = 5.0;       ///< × r_avg: the patch χ, as for the height map
  double feature_band = 2.0;       ///< r_f, × r_avg
  double sigma_f = 2.0;            ///< σ_f, × r_avg
  /// |ω1−ω2|/(ω1+ω2) below this marks a balance point: its dominant normal is a coin toss
  /// (the measurements: docs/tuning/point_labels.md).
  double balance_threshold = 0.06;
  int threads = 0;
};

struct PointLabels {
  std::vector<uint8_t> feature;   ///< N, 1 = feature point (ℜ), 0 = non-feature (ℑ)
  std::vector<uint8_t> balance;   ///< N, 1 = balance point (feature points only)
  Normals normal;                 ///< N×3 surface-GT normal
  Normals n1, n2;                 ///< N×3, dominant first
  std::vector<float> w1, w2;      ///< N, ω1 ≥ ω2
  std::vector<float> theta;       ///< N, radians
  std::vector<float> weight;      ///< N, g(θ)
  std::vector<uint32_t> nearest_clean;  ///< N, index of the clean sample nearest to the point

  size_t size() const { return feature.size(); }
};

/// g(θ) = exp(1 − (cos θ / cos σ_θ)²) with σ_θ = 30°: 0.717 at θ = 0, 1 at 30°, e at 90°.
double classifier_weight(double theta);

/// Inputs: the noisy cloud N×3 and its kd-tree, its r_avg (> 0), the clean samples and their
/// kd-tree, and Ψ (may be empty: then no point is a feature point). Returns N labels per
/// field. Throws dfnf::Error when r_avg is not positive.
PointLabels compute_point_labels(const Points& noisy, const KdTree& noisy_tree, double r_avg,
                                 const SurfaceSamples& clean, const KdTree& clean_tree, const Points& sharp_set,
                                 const LabelParams& params = {});

}  // namespace dfnf
