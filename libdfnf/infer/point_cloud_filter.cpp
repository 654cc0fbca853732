#include "infer/point_cloud_filter.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"
#include "geometry/surface_noise.h"
#include "infer/model_set.h"
#include "patch/height_map.h"
#include "patch/patch_frame_labels.h"
#include "patch/resize_maps.h"

namespace dfnf {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Runs `model` over the maps of `centers` in batches; `consume(first, output)` gets each
// batch's output (B×K) with the frames of that batch.
// `on_batch(done)` after each batch, with the maps done so far.
template <class Consume>
void run_batches(const HeightMapGenerator& generator, const Points& centers, LoadedModel& loaded, size_t batch_size,
                 NetworkWork& work, Consume consume, const std::function<void(size_t)>& on_batch = {}) {
  torch::NoGradGuard no_grad;
  const int m = generator.size();
  const int input = loaded.model->input_size();
  std::vector<float> maps, resized;
  std::vector<Mat3> frames;
  for (size_t first = 0; first < centers.size(); first += batch_size) {
    const size_t count = std::min(batch_size, centers.size() - first);
    maps.resize(count * m * m);
    frames.resize(count);
    generator.compute_into(centers.data() + first, count, maps.data(), frames.data(), nullptr);
    float* data = maps.data();
    if (input != m) {
      resized.resize(count * input * input);
      resize_maps(maps.data(), count, m, input, resized.data());
      data = resized.data();
    }
    const torch::Tensor x = torch::from_blob(data, {static_cast<int64_t>(count), 1, input, input});
    const auto forward_start = Clock::now();
    const torch::Tensor out = loaded.model->forward(x).contiguous();
    work.seconds += since(forward_start);
    work.maps += count;
    consume(first, out, frames);
    if (on_batch) on_batch(first + count);
  }
}

// The net's normal at each centre, in the world frame, and, for a feature net, its second
// normal into `second` and the probability that the point lies on the first one's face into
// `membership`. A 6-output net (ordered pair) gives its dominant normal first, with
// membership 1. A 7-output net (unordered pair plus a membership logit) gives its likelier face
// first, with that face's probability (≥ ½).
void predict_normals(const HeightMapGenerator& generator, const Points& centers, LoadedModel& loaded, size_t batch_size,
                     NetworkWork& work, Normals& dominant, Normals* second = nullptr,
                     std::vector<float>* membership = nullptr, const std::function<void(size_t)>& on_batch = {}) {
  dominant.assign(centers.size(), Vec3::Zero());
  if (second) second->assign(centers.size(), Vec3::Zero());
  if (membership) membership->assign(centers.size(), 1.0f);
  run_batches(generator, centers, loaded, batch_size, work,
              [&](size_t first, const torch::Tensor& out, const std::vector<Mat3>& frames) {
                const float* o = out.data_ptr<float>();
                const int64_t stride = out.size(1);
                for (int64_t b = 0; b < out.size(0); ++b) {
                  const float* row = o + b * stride;
                  Vec3 normal = patch_output_to_normal(frames[b], Vec3(row[0], row[1], row[2]));
                  if (normal.squaredNorm() == 0) normal = frames[b].col(2);  // a degenerate output: the PCA normal
                  Vec3 other = stride >= 6 ? patch_output_to_normal(frames[b], Vec3(row[3], row[4], row[5])) : Vec3::Zero();
                  float p = 1.0f;
                  if (stride >= 7) {
                    p = 1.0f / (1.0f + std::exp(-row[6]));
                    if (p < 0.5f && other.squaredNorm() > 0) {
                      std::swap(normal, other);
                      p = 1.0f - p;
                    }
                  }
                  dominant[first + b] = normal;
                  if (second) (*second)[first + b] = other;
                  if (membership) (*membership)[first + b] = p;
                }
              },
              on_batch);
}

Points gather(const Points& points, const std::vector<size_t>& rows) {
  Points out(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) out[k] = points[rows[k]];
  return out;
}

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

Points perturbed_centers(const Points& cloud, const std::vector<float>& scores, const std::vector<uint8_t>& feature,
                         double r_avg, double neighbors_radius, int threads) {
  Points centers = cloud;
  const KdTree tree(cloud);
  const long n = static_cast<long>(cloud.size());
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> patch;
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      if (!feature[i]) continue;
      tree.radius_search(cloud[i], neighbors_radius, patch);
      size_t lowest = static_cast<size_t>(i);
      for (const Neighbor& nb : patch)
        if (nb.first != static_cast<size_t>(i) &&
            (lowest == static_cast<size_t>(i) || scores[nb.first] < scores[lowest] ||
             (scores[nb.first] == scores[lowest] && nb.first < lowest)))
          lowest = nb.first;
      const Vec3 direction = cloud[lowest] - cloud[i];
      if (direction.norm() > 0) centers[i] = cloud[i] + scores[i] * r_avg * direction.normalized();
    }
  }
  return centers;
}

PassResult estimate_normals(const Points& cloud, ModelSet& models, const InferenceParams& params, StageTimes* times,
                            const StageCallback& on_stage) {
  // Shares of the call: the classifier's maps, then the normal nets' maps, then voting.
  const auto report = [&](const char* stage, double begin, double end, size_t done, size_t total) {
    if (on_stage) on_stage(stage, begin + (end - begin) * (total ? static_cast<double>(done) / total : 1.0));
  };
  StageTimes local;
  StageTimes& t = times ? *times : local;
  torch::set_num_threads(resolve_threads(params.threads));
  PassResult pass;
  auto start = Clock::now();
  const KdTree tree(cloud);
  AverageSpacingParams spacing = params.spacing;
  spacing.threads = params.threads;
  pass.r_avg = compute_average_spacing(cloud, tree, spacing, &pass.typical);
  // Each model sees maps made the way it was trained (the frame centre may differ; the radius
  // is the same for all three, checked by load_model_set).
  auto maps_for = [&](const LoadedModel& model) {
    HeightMapParams hm = model.config.height_map;
    hm.threads = params.threads;
    return HeightMapGenerator(cloud, tree, pass.r_avg, hm);
  };
  const HeightMapGenerator classifier_maps = maps_for(models.classifier);
  const HeightMapGenerator feature_maps = maps_for(models.feature);
  const HeightMapGenerator nonfeature_maps = maps_for(models.nonfeature);
  t.spacing += since(start);

  const size_t n = cloud.size();
  const double threshold = feature_threshold(params, models);
  start = Clock::now();
  pass.scores.resize(n);
  pass.feature.resize(n);
  run_batches(classifier_maps, cloud, models.classifier, params.batch_size, t.classifier,
              [&](size_t first, const torch::Tensor& out, const std::vector<Mat3>&) {
                const torch::Tensor score = LeNetImpl::score(out);
                const float* s = score.data_ptr<float>();
                for (int64_t b = 0; b < score.size(0); ++b) {
                  pass.scores[first + b] = s[b];
                  pass.feature[first + b] = s[b] > threshold;
                }
              },
              [&](size_t done) { report("classify", 0.0, 0.45, done, n); });
  t.classify += since(start);

  start = Clock::now();
  pass.centers = params.perturb ? perturbed_centers(cloud, pass.scores, pass.feature, pass.r_avg, classifier_maps.radius(), params.threads)
                                : cloud;
  t.perturb += since(start);

  start = Clock::now();
  pass.normals.assign(n, Vec3::Zero());
  pass.secondary.assign(n, Vec3::Zero());
  std::vector<size_t> feature_rows, other_rows;
  for (size_t i = 0; i < n; ++i) (pass.feature[i] ? feature_rows : other_rows).push_back(i);
  pass.membership.assign(n, 1.0f);
  Normals dominant, second;
  std::vector<float> membership;
  const bool fallback = params.vote && params.no_rival_fallback;
  const size_t normal_maps = feature_rows.size() + (fallback ? n : other_rows.size());
  predict_normals(feature_maps, gather(pass.centers, feature_rows), models.feature, params.batch_size, t.feature, dominant,
                  &second, &membership, [&](size_t done) { report("normals", 0.45, 0.9, done, normal_maps); });
  for (size_t k = 0; k < feature_rows.size(); ++k) {
    pass.normals[feature_rows[k]] = dominant[k];
    pass.secondary[feature_rows[k]] = second[k];
    pass.membership[feature_rows[k]] = membership[k];
  }
  // The non-feature net, about p itself. For the voting fallback it runs at every point, the
  // feature points too: where voting finds no second face in the ball, its normal is the better one.
  Normals plain;
  const auto after_feature = [&](size_t done) { report("normals", 0.45, 0.9, feature_rows.size() + done, normal_maps); };
  if (fallback) {
    predict_normals(nonfeature_maps, cloud, models.nonfeature, params.batch_size, t.nonfeature, plain, nullptr, nullptr,
                    after_feature);
    for (const size_t i : other_rows) pass.normals[i] = plain[i];
  } else {
    predict_normals(nonfeature_maps, gather(cloud, other_rows), models.nonfeature, params.batch_size, t.nonfeature, dominant,
                    nullptr, nullptr, after_feature);
    for (size_t k = 0; k < other_rows.size(); ++k) pass.normals[other_rows[k]] = dominant[k];
  }
  report("voting", 0.9, 1.0, 0, 1);
  const auto voting_start = Clock::now();
  if (params.vote) {
    NormalVotingParams voting = params.voting;
    voting.threads = params.threads;
    Normals hedged;
    vote_normals(cloud, tree, pass.r_avg, pass.normals, &pass.typical, voting, params.hedge ? &hedged : nullptr,
                 fallback ? &plain : nullptr);
    pass.sharp = pass.normals;
    if (params.hedge) pass.normals = std::move(hedged);
  } else {
    pass.sharp = pass.normals;
    if (params.hedge)
      for (const size_t i : feature_rows)
        pass.normals[i] = expected_angle_minimizer(pass.sharp[i], pass.secondary[i], pass.membership[i]);
  }
  t.voting += since(voting_start);
  t.normals += since(start);
  report("voting", 0.9, 1.0, 1, 1);
  return pass;
}

namespace {

// The RMS distance between corresponding points of `a` and `b`, over the `typical` ones (a far
// cluster, which barely moves, would lower it).
double rms_distance(const Points& a, const Points& b, const std::vector<uint8_t>& typical) {
  double sum = 0;
  size_t counted = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (typical[i]) {
      sum += (a[i] - b[i]).squaredNorm();
      ++counted;
    }
  return counted ? std::sqrt(sum / static_cast<double>(counted)) : 0.0;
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
  if (params.iterations < 1) throw Error("inference: iterations (kappa) must be at least 1");
  if (params.adaptive && !(params.max_shift >= 0 && params.stop_shift >= 0 && params.total_shift >= 0))
    throw Error("inference: max_shift, stop_shift and total_shift must be 0 or positive");
  StageTimes local;
  StageTimes& t = times ? *times : local;
  const int passes = params.move_points ? params.iterations : 1;
  const bool adaptive = params.move_points && params.adaptive;
  const Points start = adaptive ? cloud : Points{};
  Points before;
  double noise = 0;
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
      }
      before = cloud;
      update_positions(cloud, pass.sharp, update, &pass.typical);
      pass.moved = adaptive ? cap_moves(cloud, start, before, params.max_shift * noise, pass.typical)
                            : cap_moves(cloud, before, before, std::numeric_limits<double>::infinity(), pass.typical);
      pass.noise = noise;
      const double travelled = adaptive && params.total_shift > 0 ? scale_back(cloud, start, params.total_shift * noise, pass.typical) : 0;
      if (travelled > 0)
        pass.stopped = "pass " + std::to_string(iteration) + " took the points " + format_number(travelled) +
                       " (RMS) from the input, past " + format_number(params.total_shift) + " × the noise " +
                       format_number(noise);
      else if (adaptive && pass.moved <= params.stop_shift * noise)
        pass.stopped = "pass " + std::to_string(iteration) + " moved the points by " + format_number(pass.moved) +
                       " (RMS), under " + format_number(params.stop_shift) + " × the noise " + format_number(noise);
      else if (adaptive && iteration == passes)
        pass.stopped = "the most passes, " + std::to_string(passes) + ", were run";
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
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      if (!exclude[i]) continue;
      tree.knn_search(cloud[i], static_cast<size_t>(update.k), found);
      Vec3 p = cloud[i];
      for (int iteration = 0; iteration < update.iterations; ++iteration) {
        Vec3 step = Vec3::Zero();
        for (const Neighbor& nb : found) step += normals[nb.first] * normals[nb.first].dot(inliers[nb.first] - p);
        p += step / static_cast<double>(found.size());
      }
      cloud[i] = p;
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
    for (size_t i = 0; i < cloud.size(); ++i)
      if (exclude[i]) {
        const size_t nearest = tree.nearest(original[i]);
        full.normals[i] = part.normals[nearest];
        full.sharp[i] = part.sharp[nearest];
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
