#include "ground_truth/point_labels.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

namespace {
constexpr double kCos30 = 0.86602540378443864676;
}

PairRule parse_pair_rule(const std::string& name, const std::string& where) {
  if (name == "across") return PairRule::Across;
  if (name == "widest") return PairRule::Widest;
  throw Error(where + ": unknown pair rule '" + name + "' (expected across or widest)");
}

std::string pair_rule_name(PairRule rule) { return rule == PairRule::Across ? "across" : "widest"; }

double classifier_weight(double theta) {
  const double c = std::cos(theta) / kCos30;
  return std::exp(1.0 - c * c);
}

PointLabels compute_point_labels(const Points& noisy, const KdTree& noisy_tree, double r_avg,
                                 const SurfaceSamples& clean, const KdTree& clean_tree, const Points& sharp_set,
                                 const LabelParams& params) {
  if (!(r_avg > 0)) throw Error("labels: r_avg must be positive");
  const long n = static_cast<long>(noisy.size());
  const int threads = resolve_threads(params.threads);
  PointLabels labels;
  labels.feature.assign(n, 0);
  labels.balance.assign(n, 0);
  labels.normal.resize(n);
  labels.n1.resize(n);
  labels.n2.resize(n);
  labels.w1.assign(n, 0);
  labels.w2.assign(n, 0);
  labels.theta.assign(n, 0);
  labels.weight.assign(n, 0);
  labels.nearest_clean.resize(n);

  const double band2 = std::pow(params.feature_band * r_avg, 2);
  std::unique_ptr<KdTree> sharp_tree;
  if (!sharp_set.empty()) sharp_tree = std::make_unique<KdTree>(sharp_set);

  // Pass 1: surface-GT normal and feature flag of every point.
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const size_t c = clean_tree.nearest(noisy[i]);
    labels.nearest_clean[i] = static_cast<uint32_t>(c);
    labels.normal[i] = clean.normals[c];
    double d2 = 0;
    if (sharp_tree) sharp_tree->nearest(noisy[i], &d2);
    labels.feature[i] = sharp_tree && d2 < band2;
  }

  // Pass 2: n1, n2, ω1, ω2, θ of feature points; the rest keep their single normal.
  const double radius = params.patch_radius * r_avg;
  const double across_radius = params.across_radius * r_avg;
  const double inv_sigma2 = 1.0 / std::pow(params.sigma_f * r_avg, 2);
#pragma omp parallel num_threads(threads)
  {
    std::vector<Neighbor> patch, near_clean;
    std::vector<std::pair<int, size_t>> faces;  // (source face, a neighbour on it)
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      if (!labels.feature[i]) {
        labels.n1[i] = labels.n2[i] = labels.normal[i];
        labels.w1[i] = 1.0f;
        labels.weight[i] = static_cast<float>(classifier_weight(0.0));
        continue;
      }
      noisy_tree.radius_search(noisy[i], radius, patch);
      Vec3 a = labels.normal[i], b = labels.normal[i];
      if (params.pair_rule == PairRule::Across) {
        // The own face, and the clean normal farthest from it nearby: the face across the crease.
        clean_tree.radius_search(noisy[i], across_radius, near_clean);
        double best = 2.0;
        for (const Neighbor& nb : near_clean) {
          const Vec3& nc = clean.normals[nb.first];
          const double c = std::abs(a.dot(nc));
          if (c < best) {
            best = c;
            b = nc;
          }
        }
      } else {
        // One normal per distinct face: samples of one face share its normal. Sorted by face so
        // that ties between equally good pairs resolve the same way on every run.
        faces.clear();
        for (const Neighbor& nb : patch) faces.emplace_back(clean.faces[labels.nearest_clean[nb.first]], nb.first);
        std::sort(faces.begin(), faces.end());
        faces.erase(std::unique(faces.begin(), faces.end(),
                                [](const auto& x, const auto& y) { return x.first == y.first; }),
                    faces.end());
        double best = 2.0;
        for (size_t u = 0; u < faces.size(); ++u) {
          const Vec3& nu = labels.normal[faces[u].second];
          for (size_t v = u + 1; v < faces.size(); ++v) {
            const Vec3& nv = labels.normal[faces[v].second];
            const double c = std::abs(nu.dot(nv));
            if (c < best) {
              best = c;
              a = nu;
              b = nv;
            }
          }
        }
      }
      // Priorities: each neighbour votes for the plane through p it lies closer to.
      double w_a = 0, w_b = 0;
      for (const Neighbor& nb : patch) {
        const Vec3 d = noisy[nb.first] - noisy[i];
        const double ea = std::exp(-std::pow(d.dot(a), 2) * inv_sigma2);
        const double eb = std::exp(-std::pow(d.dot(b), 2) * inv_sigma2);
        const double sum = ea + eb;
        if (sum > 0) {
          w_a += ea / sum;
          w_b += eb / sum;
        } else {  // both planes are many σ_f away: no preference
          w_a += 0.5;
          w_b += 0.5;
        }
      }
      if (w_b > w_a) {
        std::swap(a, b);
        std::swap(w_a, w_b);
      }
      labels.n1[i] = a;
      labels.n2[i] = b;
      labels.w1[i] = static_cast<float>(w_a);
      labels.w2[i] = static_cast<float>(w_b);
      const double theta = std::acos(std::clamp(std::abs(a.dot(b)), 0.0, 1.0));
      labels.theta[i] = static_cast<float>(theta);
      labels.weight[i] = static_cast<float>(classifier_weight(theta));
      labels.balance[i] = (w_a - w_b) < params.balance_threshold * (w_a + w_b);
    }
  }
  return labels;
}

}  // namespace dfnf
