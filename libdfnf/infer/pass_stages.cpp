#include "infer/pass_stages.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"
#include "geometry/normal_voting.h"
#include "infer/model_set.h"
#include "infer/point_cloud_filter.h"
#include "patch/patch_frame_labels.h"
#include "patch/resize_maps.h"

namespace dfnf {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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
    torch::Tensor x = torch::from_blob(data, {static_cast<int64_t>(count), 1, input, input});
    // LibTorch's CPU kernels round a batch of one map differently from any larger batch (the
    // ResNets by up to 3e-6); a lone map runs twice over, so that a map's output never depends
    // on how the maps were batched (a tiled run batches each tile's rows).
    if (count == 1) x = x.repeat({2, 1, 1, 1});
    const auto forward_start = Clock::now();
    const torch::Tensor out = loaded.model->forward(x).narrow(0, 0, static_cast<int64_t>(count)).contiguous();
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

std::vector<size_t> all_rows(size_t n) {
  std::vector<size_t> rows(n);
  for (size_t i = 0; i < n; ++i) rows[i] = i;
  return rows;
}

HeightMapGenerator maps_for(const Points& cloud, const KdTree& tree, double r_avg, const LoadedModel& model, int threads) {
  HeightMapParams hm = model.config.height_map;
  hm.threads = threads;
  return HeightMapGenerator(cloud, tree, r_avg, hm);
}

Points perturb_centers(const Points& cloud, const KdTree& tree, const std::vector<float>& scores,
                       const std::vector<uint8_t>& feature, double r_avg, double neighbors_radius, int threads,
                       const std::vector<size_t>* rows) {
  Points centers = cloud;
  const long n = static_cast<long>(rows ? rows->size() : cloud.size());
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> patch;
#pragma omp for schedule(dynamic, 64)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
      if (!feature[i]) continue;
      tree.radius_search(cloud[i], neighbors_radius, patch);
      size_t lowest = i;
      for (const Neighbor& nb : patch)
        if (nb.first != i &&
            (lowest == i || scores[nb.first] < scores[lowest] || (scores[nb.first] == scores[lowest] && nb.first < lowest)))
          lowest = nb.first;
      const Vec3 direction = cloud[lowest] - cloud[i];
      if (direction.norm() > 0) centers[i] = cloud[i] + scores[i] * r_avg * direction.normalized();
    }
  }
  return centers;
}

}  // namespace

// Each model sees maps made the way it was trained (the frame centre may differ; the radius is
// the same for all three, checked by load_model_set).
PassMaps::PassMaps(const Points& cloud, const KdTree& tree, double r_avg, const ModelSet& models, int threads)
    : classifier(maps_for(cloud, tree, r_avg, models.classifier, threads)),
      feature(maps_for(cloud, tree, r_avg, models.feature, threads)),
      nonfeature(maps_for(cloud, tree, r_avg, models.nonfeature, threads)) {}

void classify_points(const PassMaps& maps, ModelSet& models, const InferenceParams& params, double threshold,
                     const std::vector<size_t>* rows, PassResult& pass, StageTimes& times, const BatchCallback& on_batch) {
  const Points& cloud = maps.classifier.cloud();
  const std::vector<size_t> chosen = rows ? *rows : all_rows(cloud.size());
  pass.scores.resize(cloud.size(), 0.0f);
  pass.feature.resize(cloud.size(), 0);
  const auto start = Clock::now();
  run_batches(maps.classifier, rows ? gather(cloud, chosen) : cloud, models.classifier, params.batch_size, times.classifier,
              [&](size_t first, const torch::Tensor& out, const std::vector<Mat3>&) {
                const torch::Tensor score = LeNetImpl::score(out);
                const float* s = score.data_ptr<float>();
                for (int64_t b = 0; b < score.size(0); ++b) {
                  const size_t i = chosen[first + b];
                  pass.scores[i] = s[b];
                  pass.feature[i] = s[b] > threshold;
                }
              },
              [&](size_t done) {
                if (on_batch) on_batch(done, chosen.size());
              });
  times.classify += since(start);
}

Points perturbed_centers(const Points& cloud, const std::vector<float>& scores, const std::vector<uint8_t>& feature,
                         double r_avg, double neighbors_radius, int threads, const std::vector<size_t>* rows) {
  const KdTree tree(cloud);
  return perturb_centers(cloud, tree, scores, feature, r_avg, neighbors_radius, threads, rows);
}

void estimate_point_normals(const Points& cloud, const KdTree& tree, const PassMaps& maps, ModelSet& models,
                            const InferenceParams& params, double r_avg, const std::vector<size_t>* rows, PassResult& pass,
                            Normals& plain, StageTimes& times, const BatchCallback& on_batch) {
  const size_t n = cloud.size();
  auto start = Clock::now();
  pass.centers = params.perturb ? perturb_centers(cloud, tree, pass.scores, pass.feature, r_avg, maps.classifier.radius(),
                                                  params.threads, rows)
                                : cloud;
  times.perturb += since(start);

  start = Clock::now();
  pass.normals.resize(n, Vec3::Zero());
  pass.secondary.resize(n, Vec3::Zero());
  pass.membership.resize(n, 1.0f);
  std::vector<size_t> feature_rows, other_rows;
  const std::vector<size_t> chosen = rows ? *rows : all_rows(n);
  for (const size_t i : chosen) (pass.feature[i] ? feature_rows : other_rows).push_back(i);
  Normals dominant, second;
  std::vector<float> membership;
  const bool fallback = params.vote && params.no_rival_fallback;
  const size_t normal_maps = feature_rows.size() + (fallback ? chosen.size() : other_rows.size());
  const auto report = [&](size_t done) {
    if (on_batch) on_batch(done, normal_maps);
  };
  predict_normals(maps.feature, gather(pass.centers, feature_rows), models.feature, params.batch_size, times.feature,
                  dominant, &second, &membership, report);
  for (size_t k = 0; k < feature_rows.size(); ++k) {
    pass.normals[feature_rows[k]] = dominant[k];
    pass.secondary[feature_rows[k]] = second[k];
    pass.membership[feature_rows[k]] = membership[k];
  }
  // The non-feature net, about p itself. For the voting fallback it runs at every point, the
  // feature points too: where voting finds no second face in the ball, its normal is the better one.
  const auto after_feature = [&](size_t done) { report(feature_rows.size() + done); };
  const std::vector<size_t>& plain_rows = fallback ? chosen : other_rows;
  predict_normals(maps.nonfeature, gather(cloud, plain_rows), models.nonfeature, params.batch_size, times.nonfeature,
                  dominant, nullptr, nullptr, after_feature);
  if (fallback) plain.resize(n, Vec3::Zero());
  for (size_t k = 0; k < plain_rows.size(); ++k) {
    if (fallback) plain[plain_rows[k]] = dominant[k];
    if (!pass.feature[plain_rows[k]]) pass.normals[plain_rows[k]] = dominant[k];
  }
  times.normals += since(start);
}

void check_pass_params(const InferenceParams& params) {
  if (params.iterations < 1) throw Error("inference: iterations (kappa) must be at least 1");
  if (params.adaptive && !(params.max_shift >= 0 && params.stop_shift >= 0 && params.total_shift >= 0 &&
                           params.full_update_noise >= 0))
    throw Error("inference: max_shift, stop_shift, total_shift and full_update_noise must be 0 or positive");
}

int noise_adapted_update_k(const InferenceParams& params, double noise, double r_avg) {
  const int full = params.update.k;
  if (!params.adaptive || !params.move_points || !(params.full_update_noise > 0) || !(r_avg > 0)) return full;
  const double share = noise / (params.full_update_noise * r_avg);
  if (!(share < 1)) return full;
  const int k = static_cast<int>(std::lround(full * share));
  return std::min(full, std::max(kMinAdaptiveUpdateK, k));  // a k under the floor stays as set
}

std::string adaptive_stop_reason(const InferenceParams& params, int iteration, int passes, double moved, double travelled,
                                 double noise) {
  const auto number = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return std::string(text);
  };
  const std::string pass = "pass " + std::to_string(iteration);
  if (travelled > 0)
    return pass + " took the points " + number(travelled) + " (RMS) from the input, past " + number(params.total_shift) +
           " × the noise " + number(noise);
  if (moved <= params.stop_shift * noise)
    return pass + " moved the points by " + number(moved) + " (RMS), under " + number(params.stop_shift) + " × the noise " +
           number(noise);
  if (iteration == passes) return "the most passes, " + std::to_string(passes) + ", were run";
  return "";
}

void vote_point_normals(const Points& cloud, const KdTree& tree, double r_avg, double plane_noise,
                        const InferenceParams& params, const std::vector<size_t>* rows, const Normals& plain,
                        PassResult& pass, StageTimes& times) {
  const auto start = Clock::now();
  const size_t n = cloud.size();
  const std::vector<size_t> chosen = rows ? *rows : all_rows(n);
  pass.sharp.resize(n, Vec3::Zero());
  if (params.vote) {
    NormalVotingParams voting = params.voting;
    voting.threads = params.threads;
    Normals sharp = pass.normals, hedged;
    const bool fallback = params.no_rival_fallback;
    vote_normals_given_noise(cloud, tree, r_avg, plane_noise, sharp, rows, voting, params.hedge ? &hedged : nullptr,
                             fallback ? &plain : nullptr);
    for (const size_t i : chosen) {
      pass.sharp[i] = sharp[i];
      pass.normals[i] = params.hedge ? hedged[i] : sharp[i];
    }
  } else {
    for (const size_t i : chosen) {
      pass.sharp[i] = pass.normals[i];
      if (params.hedge && pass.feature[i])
        pass.normals[i] = expected_angle_minimizer(pass.sharp[i], pass.secondary[i], pass.membership[i]);
    }
  }
  times.voting += since(start);
  times.normals += since(start);
}

}  // namespace dfnf
