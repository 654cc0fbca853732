#pragma once
/// \file
/// Classical normal estimators, the paper's Table 1 baselines, run in the same process as dfnf.
/// Every neighbourhood is given in multiples of r_avg (geometry/average_spacing.h, measured on
/// the cloud being processed) or as a neighbour count, never in absolute units, so that the
/// parameters carry over between clouds of any scale. Normals are unit and unoriented.
/// configs/baselines.yaml sets every field (baselines/baseline_config.h); docs/baselines.md says
/// how its values were tuned on training meshes.
///
/// Defaults (at 1 % noise on 20K points σ ≈ r_avg, so every estimator needs a wide
/// neighbourhood; docs/evaluation.md, "Baselines"):
///   - PCA (Hoppe 1992): plane fit to the k = 100 nearest neighbours;
///   - jet (CGAL jet_estimate_normals): degree-2 jet fit to k = 100 neighbours;
///   - VCM (CGAL vcm_estimate_normals): offset radius R = 5·r_avg, convolution radius 3·r_avg;
///   - BF, bilateral normal smoothing (Huang et al. 2013, §4 of "Edge-aware point set
///     resampling"): from the PCA normals, `iterations` Jacobi sweeps of
///       n_i ← normalize Σ_j θ(‖p_i − p_j‖) ψ(n_i, n_j) s_ij n_j,
///       θ(d) = exp(−d² / (h/2)²),  ψ = exp(−((1 − |n_i·n_j|) / (1 − cos σ_n))²),
///     over the neighbours within h = 5·r_avg, with s_ij = sign(n_i·n_j) because the
///     normals are unoriented; σ_n = 20°, 5 sweeps.
#include <string>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct PcaNormalParams {
  int k = 100;
};
struct JetNormalParams {
  int k = 100;
  int degree = 2;
};
struct VcmNormalParams {
  double offset_radius = 5.0;       ///< × r_avg
  double convolution_radius = 3.0;  ///< × r_avg
};
struct BilateralNormalParams {
  double radius = 5.0;       ///< h, × r_avg
  double sigma_deg = 20.0;   ///< σ_n
  int iterations = 5;
  PcaNormalParams initial;   ///< the normals smoothed
};

struct NormalBaselineParams {
  PcaNormalParams pca;
  JetNormalParams jet;
  VcmNormalParams vcm;
  BilateralNormalParams bilateral;
  int threads = 0;
};

/// The names estimate_baseline_normals() accepts: "pca", "jet", "vcm", "bf".
const std::vector<std::string>& normal_baseline_names();

/// Runs the named estimator on `points`; r_avg is measured here. Throws dfnf::Error for an
/// unknown name or a cloud smaller than the neighbourhood.
Normals estimate_baseline_normals(const std::string& method, const Points& points, const NormalBaselineParams& params = {});

Normals pca_normals(const Points& points, const PcaNormalParams& params, int threads = 0);
Normals bilateral_normals(const Points& points, double r_avg, const BilateralNormalParams& params, int threads = 0);

// CGAL (cgal_normals.cpp).
Normals jet_normals(const Points& points, const JetNormalParams& params);
Normals vcm_normals(const Points& points, double r_avg, const VcmNormalParams& params);

}  // namespace dfnf
