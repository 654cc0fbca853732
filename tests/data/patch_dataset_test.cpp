#include "data/patch_dataset.h"

#include <catch2/catch.hpp>
#include <set>

#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "data/manifest.h"
#include "geometry/kd_tree.h"
#include "io/point_cloud_io.h"
#include "patch/patch_frame_labels.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
PatchDatasetParams params_for(const std::string& manifest, PatchTask task) {
  PatchDatasetParams p;
  p.manifest = manifest;
  p.task = task;
  p.patches_per_mesh = 100;
  p.validation_fraction = 0.2;
  p.validation_patches_per_mesh = 50;
  return p;
}
// The labels of the tiny dataset's two clouds (test::build_tiny_dataset into DIR/ds).
struct TinyClouds {
  explicit TinyClouds(const test::TempDir& dir) {
    read_labeled_cloud(dir.file("ds/tetrahedron/noise_0.01.ply"), noisy[0], labels[0]);
    read_labeled_cloud(dir.file("ds/dragknob/noise_0.01.ply"), noisy[1], labels[1]);
  }
  Points noisy[2];
  PointLabels labels[2];
};
}  // namespace

TEST_CASE("patches are drawn per mesh, reproducibly, from the right points", "[data]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"));
  const TinyClouds clouds(dir);
  const PointLabels* labels = clouds.labels;
  for (PatchTask task : {PatchTask::Classify, PatchTask::FeatureNormals, PatchTask::NonFeatureNormals}) {
    const PatchDataset data(params_for(manifest, task));
    const std::vector<PatchRef> epoch = data.epoch_patches(3);
    REQUIRE(epoch.size() == 200);  // 100 per mesh
    const std::vector<PatchRef> again = data.epoch_patches(3);
    CHECK(std::equal(epoch.begin(), epoch.end(), again.begin(), [](auto a, auto b) { return a.cloud == b.cloud && a.point == b.point; }));
    std::set<std::pair<uint32_t, uint32_t>> train_points;
    for (const PatchRef& r : epoch) {
      const PointLabels& l = labels[r.cloud];
      if (task == PatchTask::FeatureNormals) REQUIRE((l.feature[r.point] && !l.balance[r.point]));
      if (task == PatchTask::NonFeatureNormals) REQUIRE_FALSE(l.feature[r.point]);
      train_points.insert({r.cloud, r.point});
    }
    for (const PatchRef& r : data.validation_patches()) CHECK(train_points.count({r.cloud, r.point}) == 0);
    std::vector<uint64_t> keys(16);
    for (size_t k = 0; k < keys.size(); ++k) keys[k] = 100 + k;
    PatchBatch batch;
    data.make_batch(epoch.data(), 16, keys.data(), batch);
    CHECK(batch.maps.size() == 16u * 48 * 48);
    CHECK(batch.targets.size() == 16u * data.targets_per_sample());
    for (size_t b = 0; b < 16; ++b) {
      const float* t = batch.targets.data() + b * data.targets_per_sample();
      if (task == PatchTask::Classify) {
        CHECK(t[0] + t[1] == 1.0f);
        CHECK(batch.weights[b] == Approx(labels[epoch[b].cloud].weight[epoch[b].point]));
      } else {
        for (int h = 0; h < data.targets_per_sample(); h += 3) {
          CHECK(t[h + 2] >= 0);  // each normal flipped to z ≥ 0
          CHECK(std::sqrt(t[h] * t[h] + t[h + 1] * t[h + 1] + t[h + 2] * t[h + 2]) == Approx(1.0f));
        }
      }
    }
    PatchBatch same;
    data.make_batch(epoch.data(), 16, keys.data(), same);
    CHECK(same.maps == batch.maps);
  }
}

TEST_CASE("pair targets keep balance points and carry the point's face, epochs can have a fixed size", "[data]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"));
  const TinyClouds clouds(dir);
  const PointLabels* labels = clouds.labels;
  PatchDatasetParams p = params_for(manifest, PatchTask::FeatureNormals);
  p.pair_targets = true;
  p.patches_per_epoch = 333;
  const PatchDataset data(p);
  CHECK(data.targets_per_sample() == 7);
  const std::vector<PatchRef> epoch = data.epoch_patches(1);
  REQUIRE(epoch.size() == 333);
  CHECK(data.patches_per_epoch() == 333);
  size_t balance = 0;
  for (const PatchRef& r : epoch) {
    REQUIRE(labels[r.cloud].feature[r.point]);
    balance += labels[r.cloud].balance[r.point];
  }
  CHECK(balance > 0);  // the ordered target leaves these out; the pair target does not
  PatchBatch batch;
  data.make_batch(epoch.data(), 64, nullptr, batch);
  size_t first = 0;
  for (size_t b = 0; b < 64; ++b) {
    const float m = batch.targets[b * 7 + 6];
    REQUIRE((m == 0.0f || m == 1.0f));
    const PointLabels& l = labels[epoch[b].cloud];
    const size_t i = epoch[b].point;
    // m says which of n1, n2 is the face of the point's surface GT.
    const Vec3& own = m == 1.0f ? l.n1[i] : l.n2[i];
    const Vec3& other = m == 1.0f ? l.n2[i] : l.n1[i];
    CHECK(std::abs(own.dot(l.normal[i])) >= std::abs(other.dot(l.normal[i])));
    first += m == 1.0f;
  }
  CHECK(first > 0);
}

TEST_CASE("residual-noise copies train on the same points with a fifth of the noise", "[data]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"));
  PatchDatasetParams p = params_for(manifest, PatchTask::NonFeatureNormals);
  p.validation_meshes = {"dragknob"};
  const PatchDataset plain(p);
  p.residual_noise_scale = 0.2;
  const PatchDataset data(p);
  // Clouds in manifest order: tetrahedron, its copy, dragknob (validation only: no copy).
  REQUIRE(plain.clouds() == 2);
  REQUIRE(data.clouds() == 3);
  size_t from_copy = 0;
  for (const PatchRef& r : data.epoch_patches(2)) {
    REQUIRE(r.cloud < 2);
    from_copy += r.cloud == 1;
  }
  CHECK(from_copy > 30);  // 100 patches, split evenly between the cloud and its copy
  CHECK(from_copy < 70);
  // residual_noise_share sets the copies' part of the patches.
  for (const double share : {0.1, 0.75, 1.0}) {
    PatchDatasetParams shared_params = p;
    shared_params.patches_per_mesh = 2000;
    shared_params.residual_noise_share = share;
    const PatchDataset shared(shared_params);
    size_t copies = 0;
    for (const PatchRef& r : shared.epoch_patches(2)) copies += r.cloud == 1;
    INFO("share " << share);
    CHECK(copies == Approx(2000 * share).margin(90));  // about 4 standard deviations at share 0.5
  }
  for (const PatchRef& r : data.validation_patches()) CHECK(r.cloud == 2);
  // residual_noise_featured_only copies only meshes with feature points in the manifest.
  {
    PatchDatasetParams featured = p;
    featured.residual_noise_featured_only = true;
    CHECK(PatchDataset(featured).clouds() == 3);  // the tetrahedron has feature points
    std::vector<ManifestEntry> entries = read_manifest(manifest);
    for (ManifestEntry& e : entries)
      if (e.mesh == "tetrahedron") e.feature = 0;
    featured.manifest = dir.file("ds/no_features.tsv");
    write_manifest(featured.manifest, entries);
    const PatchDataset uncopied(featured);
    CHECK(uncopied.clouds() == 2);
    for (const PatchRef& r : uncopied.epoch_patches(2)) CHECK(r.cloud == 0);
  }
  // The copy's maps are those of clean + 0.2 (noisy − clean), row by row, and its targets are
  // the same points' surface normals.
  const TinyClouds clouds(dir);
  const ManifestEntry entry = read_manifest(manifest)[0];
  REQUIRE(entry.mesh == "tetrahedron");
  const PointCloud clean = read_point_cloud(dir.file("ds/" + entry.clean));
  Points blended(clean.points.size());
  double moved = 0, noise = 0;
  for (size_t i = 0; i < blended.size(); ++i) {
    blended[i] = clean.points[i] + 0.2 * (clouds.noisy[0][i] - clean.points[i]);
    moved += (blended[i] - clean.points[i]).norm();
    noise += (clouds.noisy[0][i] - clean.points[i]).norm();
  }
  REQUIRE(moved == Approx(0.2 * noise));
  const KdTree tree(blended);
  const HeightMapGenerator reference(blended, tree, entry.r_avg, p.height_map);
  std::vector<PatchRef> refs;
  for (uint32_t i = 0; i < blended.size() && refs.size() < 16; i += 11)
    if (!clouds.labels[0].feature[i]) refs.push_back({1, i});
  REQUIRE(refs.size() == 16);
  PatchBatch batch;
  data.make_batch(refs.data(), refs.size(), nullptr, batch);
  HeightMapGenerator::Workspace ws;
  std::vector<float> map(48 * 48);
  for (size_t b = 0; b < refs.size(); ++b) {
    Mat3 frame;
    reference.compute_one(blended[refs[b].point], map.data(), frame, ws);
    CHECK(std::equal(map.begin(), map.end(), batch.maps.begin() + b * map.size()));
    const Vec3 target = normal_to_patch_label(frame, clouds.labels[0].normal[refs[b].point]);
    for (int d = 0; d < 3; ++d) CHECK(batch.targets[b * 3 + d] == Approx(target[d]).margin(1e-6));
  }
}

TEST_CASE("patch datasets check their inputs", "[data][errors]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 1000);
  PatchDatasetParams p = params_for(manifest, PatchTask::Classify);
  p.validation_meshes = {"fandisk"};
  REQUIRE_THROWS_WITH(PatchDataset(p), Contains("'fandisk'") && Contains("not in this dataset"));
  p.validation_meshes = {"tetrahedron", "dragknob"};
  REQUIRE_THROWS_WITH(PatchDataset(p), Contains("no training point"));
  p = params_for(dir.file("missing/manifest.tsv"), PatchTask::Classify);
  REQUIRE_THROWS_WITH(PatchDataset(p), Contains("missing/manifest.tsv"));
  // A residual-noise copy needs the clean samples row by row.
  p = params_for(manifest, PatchTask::NonFeatureNormals);
  p.residual_noise_scale = 0.2;
  PointCloud short_clean;
  short_clean.points = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  write_point_cloud(dir.file("ds/tetrahedron/clean.ply"), short_clean);
  REQUIRE_THROWS_WITH(PatchDataset(p), Contains("tetrahedron/clean.ply") && Contains("row by row"));
}
