#include "infer/point_cloud_filter.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/exact_sum.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"
#include "geometry/surface_noise.h"
#include "infer/model_set.h"
#include "geometry/average_spacing.h"
#include "geometry/normal_voting.h"

namespace dfnf {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }


}  // namespace

double feature_threshold(const InferenceParams& params, const ModelSet& models) {
  if (!(params.feature_threshold >= 0))  // NaN fails too
    throw Error("inference: the feature threshold must be 0 (the classifier's own) or positive, not " +
                std::to_string(params.feature_threshold));
  if (params.feature_threshold > 0) return params.feature_threshold;
  return models.classifier.threshold > 0 ? models.classifier.threshold : kPaperFeatureThreshold;
}

Vec3 expected_angle_minimizer(const Vec3& likelier, const Vec3& other, double p) {
  if (other.squaredNorm() == 0 || !(p < 1)) return likelier;
  const Vec3 b = likelier.dot(other) < 0 ? Vec3(-other) : other;  // unoriented: the nearer sign
  const double angle = std::acos(std::clamp(likelier.dot(b.normalized()), -1.0, 1.0));
  if (angle < 1e-9) return likelier;
  // The minimiser of p·∠(n, a)² + (1 − p)·∠(n, b)² on the arc from a to b lies at (1 − p)·angle.
  const Vec3 ortho = (b.normalized() - likelier * likelier.dot(b.normalized())).normalized();
  const double t = (1 - p) * angle;
  return (likelier * std::cos(t) + ortho * std::sin(t)).normalized();
}

PassResult estimate_normals(const Points& cloud, ModelSet& models, const InferenceParams& params, StageTimes* times,
                            const StageCallback& on_stage) {
  // Shares of the call: the classifier's maps, then the normal nets' maps, then voting.
  const auto share = [&](const char* stage, double begin, double end) -> BatchCallback {
    if (!on_stage) return {};
    return [=, &on_stage](size_t done, size_t total) {
      on_stage(stage, begin + (end - begin) * (total ? static_cast<double>(done) / total : 1.0));
    };
  };
  StageTimes local;
  StageTimes& t = times ? *times : local;
  torch::set_num_threads(resolve_threads(params.threads));
  PassResult pass;
  const auto start = Clock::now();
  const KdTree tree(cloud);
  AverageSpacingParams spacing = params.spacing;
  spacing.threads = params.threads;
  pass.r_avg = compute_average_spacing(cloud, tree, spacing, &pass.typical);
  const PassMaps maps(cloud, tree, pass.r_avg, models, params.threads);
  t.spacing += since(start);

  classify_points(maps, models, params, feature_threshold(params, models), nullptr, pass, t, share("classify", 0.0, 0.45));
  Normals plain;
  estimate_point_normals(cloud, tree, maps, models, params, pass.r_avg, nullptr, pass, plain, t, share("normals", 0.45, 0.9));
  if (on_stage) on_stage("voting", 0.9);
  const auto voting_start = Clock::now();
  NormalVotingParams voting = params.voting;
  voting.threads = params.threads;
  const double plane_noise =
      params.vote ? estimate_plane_noise(cloud, pass.normals, tree, pass.r_avg, voting, &pass.typical) : 0.0;
  t.voting += since(voting_start);
  t.normals += since(voting_start);
  vote_point_normals(cloud, tree, pass.r_avg, plane_noise, params, nullptr, plain, pass, t);
  if (on_stage) on_stage("voting", 1.0);
  return pass;
}

namespace {

// The RMS distance between corresponding points of `a` and `b`, over the `typical` ones (a far
// cluster, which barely moves, would lower it).
double rms_distance(const Points& a, const Points& b, const std::vector<uint8_t>& typical) {
  ExactSum sum;  // the same bits as a tiled run's (core/exact_sum.h)
  size_t counted = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (typical[i]) {
      sum.add((a[i] - b[i]).squaredNorm());
      ++counted;
    }
  return counted ? std::sqrt(sum.value() / static_cast<double>(counted)) : 0.0;
}

// Pulls every point of `cloud` back to within `cap` of where it started; returns the RMS
// distance between `cloud` and `before`.
double cap_moves(Points& cloud, const Points& start, const Points& before, double cap, const std::vector<uint8_t>& typical) {
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 d = cloud[i] - start[i];
    const double length = d.norm();
    if (length > cap) cloud[i] = start[i] + d * (cap / length);
  }
  return rms_distance(cloud, before, typical);
}

// Where the RMS distance between `cloud` and `start` exceeds `budget`, scales every point's
// displacement from `start` by the same factor, so that it equals `budget`; returns the RMS
// distance before, or 0 where it was within the budget.
double scale_back(Points& cloud, const Points& start, double budget, const std::vector<uint8_t>& typical) {
  const double rms = rms_distance(cloud, start, typical);
  if (!(rms > budget)) return 0;
  const double factor = budget / rms;
  for (size_t i = 0; i < cloud.size(); ++i) cloud[i] = start[i] + (cloud[i] - start[i]) * factor;
  return rms;
}

}  // namespace

PassResult filter_point_cloud(Points& cloud, ModelSet& models, const InferenceParams& params, const PassCallback& on_pass,
                              StageTimes* times, const ProgressCallback& on_progress) {
  check_pass_params(params);
  StageTimes local;
  StageTimes& t = times ? *times : local;
  const int passes = params.move_points ? params.iterations : 1;
  const bool adaptive = params.move_points && params.adaptive;
  const Points start = adaptive ? cloud : Points{};
  Points before;
  double noise = 0;
  int update_k = params.update.k;
  PassResult pass;
  int planned = params.move_points ? passes + 1 : 1;  // + the normals of the final positions
  // Within a moving pass the normals take 85 % of its time and the update the rest.
  const double estimate_share = params.move_points ? 0.85 : 1.0;
  const auto stage_of = [&](int at, double share) -> StageCallback {
    if (!on_progress) return {};
    return [&, at, share](const char* stage, double fraction) { on_progress(at, planned, stage, share * fraction); };
  };
  for (int iteration = 1; iteration <= passes; ++iteration) {
    pass = estimate_normals(cloud, models, params, &t, stage_of(iteration, estimate_share));
    if (params.move_points) {
      if (on_progress) on_progress(iteration, planned, "update", estimate_share);
      const auto begin = Clock::now();
      PositionUpdateParams update = params.update;
      update.threads = params.threads;
      if (adaptive && iteration == 1) {
        SurfaceNoiseParams noise_params;
        noise_params.threads = params.threads;
        noise = estimate_surface_noise(cloud, noise_params, &pass.typical);
        update_k = noise_adapted_update_k(params, noise, pass.r_avg);
      }
      update.k = update_k;
      before = cloud;
      update_positions(cloud, pass.sharp, update, &pass.typical);
      pass.moved = adaptive ? cap_moves(cloud, start, before, params.max_shift * noise, pass.typical)
                            : cap_moves(cloud, before, before, std::numeric_limits<double>::infinity(), pass.typical);
      pass.noise = noise;
      pass.update_k = update_k;
      const double travelled = adaptive && params.total_shift > 0 ? scale_back(cloud, start, params.total_shift * noise, pass.typical) : 0;
      if (adaptive) pass.stopped = adaptive_stop_reason(params, iteration, passes, pass.moved, travelled, noise);
      t.update += since(begin);
    }
    if (on_progress) on_progress(iteration, planned, params.move_points ? "update" : "voting", 1.0);
    if (on_pass) on_pass(iteration, cloud, pass);
    if (!pass.stopped.empty()) {
      planned = iteration + 1;
      break;
    }
  }
  if (params.move_points) {
    const PassResult ended = pass;
    pass = estimate_normals(cloud, models, params, &t, stage_of(planned, 1.0));
    pass.noise = ended.noise;
    pass.update_k = ended.update_k;
    pass.moved = ended.moved;
    pass.stopped = ended.stopped;
  }
  return pass;
}

namespace {

// Moves each excluded point by the position update with its k nearest filtered points as its
// only neighbours (their normals): outliers land on the filtered surface, while no filtered
// point ever had an outlier in its neighbourhood.
void project_onto_inliers(Points& cloud, const std::vector<uint8_t>& exclude, const Points& inliers, const Normals& normals,
                          const PositionUpdateParams& update) {
  const KdTree tree(inliers);
  const long n = static_cast<long>(cloud.size());
#pragma omp parallel num_threads(resolve_threads(update.threads))
  {
    std::vector<Neighbor> found;
    Points near;
    Normals near_normals;
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      if (!exclude[i]) continue;
      tree.knn_search(cloud[i], static_cast<size_t>(update.k), found);
      near.clear();
      near_normals.clear();
      for (const Neighbor& nb : found) {
        near.push_back(inliers[nb.first]);
        near_normals.push_back(normals[nb.first]);
      }
      cloud[i] = project_onto_planes(cloud[i], near, near_normals, update.iterations);
    }
  }
}

}  // namespace

PassResult filter_point_cloud_excluding(Points& cloud, const std::vector<uint8_t>& exclude, ModelSet& models,
                                        const InferenceParams& params, const PassCallback& on_pass, StageTimes* times,
                                        const ProgressCallback& on_progress) {
  if (exclude.size() != cloud.size()) throw Error("inference: one exclusion flag per point is needed");
  std::vector<size_t> rows;
  Points kept;
  for (size_t i = 0; i < cloud.size(); ++i)
    if (!exclude[i]) {
      rows.push_back(i);
      kept.push_back(cloud[i]);
    }
  if (rows.size() == cloud.size()) return filter_point_cloud(cloud, models, params, on_pass, times, on_progress);
  const Points original = cloud;
  auto scatter = [&](const Points& filtered, const PassResult& part) {
    PassResult full;
    full.r_avg = part.r_avg;
    full.noise = part.noise;
    full.moved = part.moved;
    full.update_k = part.update_k;
    full.stopped = part.stopped;
    full.normals.assign(cloud.size(), Vec3::UnitZ());
    full.sharp.assign(cloud.size(), Vec3::UnitZ());
    full.secondary.assign(cloud.size(), Vec3::Zero());
    full.membership.assign(cloud.size(), 1.0f);
    full.scores.assign(cloud.size(), 0.0f);
    full.feature.assign(cloud.size(), 0);
    full.centers = original;
    full.typical.assign(cloud.size(), 0);
    for (size_t k = 0; k < rows.size(); ++k) {
      full.typical[rows[k]] = part.typical[k];
      cloud[rows[k]] = filtered[k];
      full.normals[rows[k]] = part.normals[k];
      full.sharp[rows[k]] = part.sharp[k];
      full.secondary[rows[k]] = part.secondary[k];
      full.membership[rows[k]] = part.membership[k];
      full.scores[rows[k]] = part.scores[k];
      full.feature[rows[k]] = part.feature[k];
      full.centers[rows[k]] = part.centers[k];
    }
    const KdTree tree(filtered);
    std::vector<Neighbor> nearest;
    for (size_t i = 0; i < cloud.size(); ++i)
      if (exclude[i]) {
        tree.knn_search(original[i], 1, nearest);  // ties by index, as a tiled run takes them
        full.normals[i] = part.normals[nearest[0].first];
        full.sharp[i] = part.sharp[nearest[0].first];
      }
    return full;
  };
  const PassResult last = filter_point_cloud(kept, models, params,
                                             [&](int iteration, const Points& filtered, const PassResult& part) {
                                               if (!on_pass) return;
                                               const PassResult full = scatter(filtered, part);
                                               on_pass(iteration, cloud, full);
                                             },
                                             times, on_progress);
  PassResult full = scatter(kept, last);
  if (params.move_points) project_onto_inliers(cloud, exclude, kept, last.sharp, params.update);
  return full;
}

}  // namespace dfnf
