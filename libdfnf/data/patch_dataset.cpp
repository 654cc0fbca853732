#include "data/patch_dataset.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "core/error.h"
#include "core/threads.h"
#include "data/labeled_cloud.h"
#include "data/labeled_cloud_io.h"
#include "data/manifest.h"
#include "data/patch_augment.h"
#include "geometry/kd_tree.h"
#include "io/point_cloud_io.h"
#include "patch/patch_frame_labels.h"
#include "patch/resize_maps.h"

namespace dfnf {

struct PatchDataset::Cloud {
  std::string mesh;
  Points noisy;
  PointLabels labels;
  std::unique_ptr<KdTree> tree;
  std::unique_ptr<HeightMapGenerator> maps;
  std::vector<uint32_t> train_points, validation_points;  // eligible for the task
};

namespace {

bool eligible(PatchTask task, bool pair_targets, const PointLabels& labels, size_t i) {
  switch (task) {
    case PatchTask::Classify: return true;
    case PatchTask::FeatureNormals: return labels.feature[i] && (pair_targets || !labels.balance[i]);
    case PatchTask::NonFeatureNormals: return !labels.feature[i];
  }
  return false;
}

// 64 random bits as a uniform draw in [0, 1).
double unit_interval(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// A uniform draw in [0, 1) from a hash, for the per-point hold-out.
double unit_hash(uint64_t seed, const std::string& mesh, size_t i) {
  return unit_interval(derive_seed(seed, mesh, 1000003ull + i));
}

// Appends `count` patches: a uniform cloud of `clouds`, then a uniform point of points_of(cloud).
template <class PointsOf>
void draw_patches(const std::vector<uint32_t>& clouds, size_t count, PointsOf points_of, std::mt19937_64& rng,
                  std::vector<PatchRef>& out) {
  for (size_t s = 0; s < count; ++s) {
    const uint32_t c = clouds[rng() % clouds.size()];
    const std::vector<uint32_t>& points = points_of(c);
    out.push_back({c, points[rng() % points.size()]});
  }
}

// A training patch of one mesh: from its residual-noise copies with probability `copy_share`
// (when it has any), else from its noisy clouds.
template <class PointsOf>
void draw_training_patches(const std::vector<uint32_t>& clouds, const std::vector<uint32_t>& copies, double copy_share,
                           size_t count, PointsOf points_of, std::mt19937_64& rng, std::vector<PatchRef>& out) {
  for (size_t s = 0; s < count; ++s) {
    const bool from_copy = !copies.empty() && unit_interval(rng()) < copy_share;
    draw_patches(from_copy ? copies : clouds, 1, points_of, rng, out);
  }
}

}  // namespace

int PatchDataset::targets_per_sample() const {
  if (params_.task == PatchTask::Classify) return 2;
  if (params_.task == PatchTask::NonFeatureNormals) return 3;
  return params_.pair_targets ? 7 : 6;
}

size_t PatchDataset::patches_per_epoch() const {
  return params_.patches_per_epoch > 0 ? params_.patches_per_epoch : training_mesh_count_ * params_.patches_per_mesh;
}

PatchDataset::~PatchDataset() = default;

std::unique_ptr<PatchDataset::Cloud> PatchDataset::residual_noise_copy(const Cloud& cloud, const Points& clean,
                                                                       const std::string& clean_path, double r_avg) const {
  if (clean.size() != cloud.noisy.size())
    throw Error(clean_path + ": " + std::to_string(clean.size()) + " clean samples for a noisy cloud of " +
                std::to_string(cloud.noisy.size()) + " points (residual_noise_scale needs them row by row)");
  auto copy = std::make_unique<Cloud>();
  copy->mesh = cloud.mesh;
  copy->labels = cloud.labels;
  copy->train_points = cloud.train_points;
  copy->noisy.resize(cloud.noisy.size());
  const double s = params_.residual_noise_scale;
  for (size_t i = 0; i < cloud.noisy.size(); ++i) copy->noisy[i] = clean[i] + s * (cloud.noisy[i] - clean[i]);
  copy->tree = std::make_unique<KdTree>(copy->noisy);
  copy->maps = std::make_unique<HeightMapGenerator>(copy->noisy, *copy->tree, r_avg, params_.height_map);
  return copy;
}

PatchDataset::PatchDataset(const PatchDatasetParams& params) : params_(params) {
  if (params.input_size != 48 && params.input_size != 32) throw Error("patch dataset: input_size must be 48 or 32");
  const std::vector<ManifestEntry> entries = read_manifest(params.manifest);
  if (entries.empty()) throw Error(params.manifest + ": the manifest lists no clouds");
  const std::filesystem::path root = std::filesystem::path(params.manifest).parent_path();
  for (const std::string& name : params.validation_meshes)
    if (std::none_of(entries.begin(), entries.end(), [&](const ManifestEntry& e) { return e.mesh == name; }))
      throw Error(params.manifest + ": validation mesh '" + name + "' is not in this dataset");
  const bool hold_out_meshes = !params.validation_meshes.empty();
  std::set<std::string> meshes_with_features;
  for (const ManifestEntry& e : entries)
    if (e.feature > 0) meshes_with_features.insert(e.mesh);
  std::map<std::string, uint32_t> mesh_index;
  // The clean samples of the last mesh read: a mesh's noise levels share its clean.ply, and
  // the manifest lists them together.
  std::string clean_path;
  Points clean;
  std::vector<std::vector<uint32_t>> validation_clouds_of_mesh;
  for (const ManifestEntry& e : entries) {
    auto cloud = std::make_unique<Cloud>();
    cloud->mesh = e.mesh;
    read_labeled_cloud((root / e.noisy).string(), cloud->noisy, cloud->labels);
    cloud->tree = std::make_unique<KdTree>(cloud->noisy);
    cloud->maps = std::make_unique<HeightMapGenerator>(cloud->noisy, *cloud->tree, e.r_avg, params.height_map);
    const bool validation_mesh = hold_out_meshes && std::count(params.validation_meshes.begin(),
                                                               params.validation_meshes.end(), e.mesh);
    const bool excluded = !params.exclude_prefix.empty() && e.mesh.rfind(params.exclude_prefix, 0) == 0;
    for (size_t i = 0; i < cloud->noisy.size(); ++i) {
      if (!eligible(params.task, params.pair_targets, cloud->labels, i)) continue;
      const bool held_out = validation_mesh || (!hold_out_meshes && unit_hash(params.seed, e.mesh, i) < params.validation_fraction);
      if (held_out) cloud->validation_points.push_back(static_cast<uint32_t>(i));
      else if (!excluded) cloud->train_points.push_back(static_cast<uint32_t>(i));
    }
    const uint32_t index = static_cast<uint32_t>(clouds_.size());
    auto [it, inserted] = mesh_index.emplace(e.mesh, static_cast<uint32_t>(mesh_index.size()));
    if (inserted) {
      training_clouds_of_mesh_.emplace_back();
      residual_copies_of_mesh_.emplace_back();
      validation_clouds_of_mesh.emplace_back();
    }
    if (!cloud->train_points.empty()) training_clouds_of_mesh_[it->second].push_back(index);
    if (!cloud->validation_points.empty()) validation_clouds_of_mesh[it->second].push_back(index);
    std::unique_ptr<Cloud> copy;
    const bool copied = !params.residual_noise_featured_only || meshes_with_features.count(e.mesh);
    if (params.residual_noise_scale > 0 && copied && !cloud->train_points.empty()) {
      const std::string path = (root / e.clean).string();
      if (path != clean_path) {
        clean = read_point_cloud(path).points;
        clean_path = path;
      }
      copy = residual_noise_copy(*cloud, clean, path, e.r_avg);
    }
    clouds_.push_back(std::move(cloud));
    if (copy) {
      residual_copies_of_mesh_[it->second].push_back(static_cast<uint32_t>(clouds_.size()));
      clouds_.push_back(std::move(copy));
    }
  }
  training_mesh_count_ = std::count_if(training_clouds_of_mesh_.begin(), training_clouds_of_mesh_.end(),
                                       [](const auto& v) { return !v.empty(); });
  if (training_mesh_count_ == 0)
    throw Error(params.manifest + ": no training point is eligible for this model (all meshes held out, or no " +
                (params.task == PatchTask::FeatureNormals ? std::string("non-balance feature") : std::string("such")) +
                " points)");
  // The validation set: fixed once, from its own seed.
  std::mt19937_64 rng(derive_seed(params.seed, "validation", 0));
  for (const auto& clouds : validation_clouds_of_mesh)
    if (!clouds.empty())
      draw_patches(clouds, params.validation_patches_per_mesh,
                   [&](uint32_t c) -> const std::vector<uint32_t>& { return clouds_[c]->validation_points; }, rng, validation_);
}

std::vector<PatchRef> PatchDataset::epoch_patches(int epoch) const {
  std::mt19937_64 rng(derive_seed(params_.seed, "epoch", static_cast<uint64_t>(epoch)));
  std::vector<PatchRef> refs;
  refs.reserve(patches_per_epoch());
  auto points_of = [&](uint32_t c) -> const std::vector<uint32_t>& { return clouds_[c]->train_points; };
  if (params_.patches_per_epoch > 0) {
    std::vector<size_t> meshes;
    for (size_t m = 0; m < training_clouds_of_mesh_.size(); ++m)
      if (!training_clouds_of_mesh_[m].empty()) meshes.push_back(m);
    for (size_t s = 0; s < params_.patches_per_epoch; ++s) {
      const size_t m = meshes[rng() % meshes.size()];
      draw_training_patches(training_clouds_of_mesh_[m], residual_copies_of_mesh_[m], params_.residual_noise_share, 1,
                            points_of, rng, refs);
    }
  } else {
    for (size_t m = 0; m < training_clouds_of_mesh_.size(); ++m)
      if (!training_clouds_of_mesh_[m].empty())
        draw_training_patches(training_clouds_of_mesh_[m], residual_copies_of_mesh_[m], params_.residual_noise_share,
                              params_.patches_per_mesh, points_of, rng, refs);
  }
  std::shuffle(refs.begin(), refs.end(), rng);
  return refs;
}

void PatchDataset::make_batch(const PatchRef* refs, size_t count, const uint64_t* augment_keys, PatchBatch& out) const {
  constexpr int kMap = 48;
  const int size = params_.input_size;
  const int k = targets_per_sample();
  out.count = count;
  out.size = size;
  out.targets_per_sample = k;
  out.maps.resize(count * size * size);
  out.targets.resize(count * k);
  out.weights.resize(count);
  const int threads = resolve_threads(params_.threads);
  const long n = static_cast<long>(count);
#pragma omp parallel num_threads(threads)
  {
    HeightMapGenerator::Workspace ws;
    std::vector<float> map(kMap * kMap);
#pragma omp for schedule(dynamic, 8)
    for (long b = 0; b < n; ++b) {
      const Cloud& cloud = *clouds_[refs[b].cloud];
      const size_t i = refs[b].point;
      Mat3 frame;
      cloud.maps->compute_one(cloud.noisy[i], map.data(), frame, ws);
      FrameAugmentation aug;
      if (augment_keys)
        aug = draw_frame_augmentation(derive_seed(params_.seed, "augment", augment_keys[b]), params_.swap_axes,
                                      params_.flip_axes);
      augment_map(aug, map.data(), kMap);
      float* dst = out.maps.data() + b * size * size;
      if (size == kMap)
        std::copy(map.begin(), map.end(), dst);
      else
        resize_maps(map.data(), 1, kMap, size, dst);
      float* target = out.targets.data() + b * k;
      const PointLabels& l = cloud.labels;
      switch (params_.task) {
        case PatchTask::Classify:
          target[0] = l.feature[i] ? 1.0f : 0.0f;
          target[1] = l.feature[i] ? 0.0f : 1.0f;
          out.weights[b] = l.weight[i];
          break;
        case PatchTask::FeatureNormals: {
          const Vec3 a = augment_label(aug, normal_to_patch_label(frame, l.n1[i]));
          const Vec3 c = augment_label(aug, normal_to_patch_label(frame, l.n2[i]));
          for (int d = 0; d < 3; ++d) {
            target[d] = static_cast<float>(a[d]);
            target[3 + d] = static_cast<float>(c[d]);
          }
          if (params_.pair_targets)
            target[6] = std::abs(l.normal[i].dot(l.n1[i])) >= std::abs(l.normal[i].dot(l.n2[i])) ? 1.0f : 0.0f;
          out.weights[b] = 1.0f;
          break;
        }
        case PatchTask::NonFeatureNormals: {
          const Vec3 a = augment_label(aug, normal_to_patch_label(frame, l.normal[i]));
          for (int d = 0; d < 3; ++d) target[d] = static_cast<float>(a[d]);
          out.weights[b] = 1.0f;
          break;
        }
      }
    }
  }
}

}  // namespace dfnf
