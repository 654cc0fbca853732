#include "baselines/describe_baseline.h"

#include <fmt/format.h>

#include "core/error.h"

namespace dfnf {

namespace {

std::string pca(const PcaNormalParams& p) { return fmt::format("PCA (k={})", p.k); }

std::string bf(const BilateralNormalParams& p) {
  return fmt::format("BF (h={:g} r_avg, σ_n={:g}°, {} it., from PCA k={})", p.radius, p.sigma_deg, p.iterations,
                     p.initial.k);
}

std::string rounds(int n) { return fmt::format("{} round{}", n, n == 1 ? "" : "s"); }

// dfnf's update: the normal weight σ_n and the sheet weight σ_d = max(a σ̂, b ρ).
std::string weighted_update(const PositionUpdateParams& p, int n) {
  std::string weights = p.normal_sigma > 0 ? fmt::format(", σ_n={:g}", p.normal_sigma) : ", no normal weight";
  weights += p.sheet_scale > 0 ? fmt::format(", σ_d=max({:g}σ̂, {:g}ρ)", p.sheet_scale, p.min_sheet) : ", no sheet weight";
  return fmt::format("update (k={}, {} it.{}, {})", p.k, p.iterations, weights, rounds(n));
}

}  // namespace

std::string describe_normal_baseline(const std::string& method, const NormalBaselineParams& p) {
  if (method == "pca") return pca(p.pca);
  if (method == "jet") return fmt::format("jet (k={}, degree {})", p.jet.k, p.jet.degree);
  if (method == "vcm")
    return fmt::format("VCM (R={:g} r_avg, r={:g} r_avg)", p.vcm.offset_radius, p.vcm.convolution_radius);
  if (method == "bf") return bf(p.bilateral);
  throw Error("unknown normal estimator '" + method + "' (known: pca, jet, vcm, bf)");
}

std::string describe_position_baseline(const std::string& method, const PositionBaselineParams& p) {
  if (method == "jet-smooth") return fmt::format("jet smoothing (k={}, degree {})", p.jet.k, p.jet.degree);
  if (method == "bilateral")
    return fmt::format("bilateral (k={}, {:g}°, {} it., from PCA k={})", p.bilateral.k, p.bilateral.sharpness_deg,
                       p.bilateral.iterations, p.bilateral.initial.k);
  if (method == "wlop") return fmt::format("WLOP (radius {:g} r_avg, {} it.)", p.wlop.radius, p.wlop.iterations);
  if (method == "pca+update") return pca(p.pca_update.normals) + " + " + weighted_update(p.pca_update.update, p.pca_update.rounds);
  if (method == "bf+update") return bf(p.bf_update.normals) + " + " + weighted_update(p.bf_update.update, p.bf_update.rounds);
  if (method == "pca+lu2018")
    return fmt::format("{} + Lu 2018 (k={}, {} it., {})", pca(p.lu2018.normals), p.lu2018.update.k, p.lu2018.update.iterations,
                       rounds(p.lu2018.rounds));
  throw Error("unknown position filter '" + method +
              "' (known: jet-smooth, bilateral, wlop, pca+update, bf+update, pca+lu2018)");
}

}  // namespace dfnf
