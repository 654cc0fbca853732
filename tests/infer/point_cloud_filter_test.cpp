#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "infer/point_cloud_filter.h"

#include <catch2/catch.hpp>
#include <set>

#include <filesystem>

#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "comparison/compare_methods.h"
#include "fixtures.h"
#include "geometry/surface_noise.h"
#include "ground_truth/sample_mesh.h"
#include "infer/model_set.h"
#include "infer/pass_stages.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"
#include "core/triangle_mesh.h"
#include "noise/gaussian_noise.h"
#include "train/tiny_training.h"
#include "train/trainer.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("the perturbation moves the map's centre, not the point", "[infer]") {
  const Points cloud = sample_mesh_by_area(test::make_square(), {2000, 4}).points;
  const Points copy = cloud;
  std::vector<float> scores(cloud.size());
  std::vector<uint8_t> feature(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    scores[i] = static_cast<float>(0.5 + 0.5 * std::exp(-std::abs(cloud[i].x()) * 10));  // a ridge along x = 0
    feature[i] = scores[i] > 0.85;
  }
  const double r_avg = 0.03;
  const Points centers = perturbed_centers(cloud, scores, feature, r_avg, 5 * r_avg);
  CHECK(cloud == copy);
  size_t moved = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 shift = centers[i] - cloud[i];
    if (!feature[i]) {
      REQUIRE(shift.norm() == 0);
      continue;
    }
    CHECK(shift.norm() == Approx(scores[i] * r_avg));  // ε = ϖ·r_avg
    // Towards lower scores: away from the ridge.
    if (std::abs(cloud[i].x()) > 0.02) CHECK(shift.x() * cloud[i].x() > 0);
    ++moved;
  }
  CHECK(moved > 20);
}

TEST_CASE("end to end: tiny trained models filter a small real cloud, keeping count and order", "[infer][slow]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 2000);
  for (ModelKind kind : {ModelKind::Classifier, ModelKind::FeatureNormals, ModelKind::NonFeatureNormals}) {
    TrainConfig c = test::tiny_config(kind, manifest, dir.file("models/" + model_kind_name(kind)));
    c.run.epochs = 1;
    TrainOptions options;
    options.progress = false;
    train_model(c, options);
  }
  ModelSet models = load_model_set(dir.file("models"));
  Points noisy;
  PointLabels labels;
  read_labeled_cloud(dir.file("ds/dragknob/noise_0.01.ply"), noisy, labels);
  Points cloud = noisy;
  InferenceParams params;
  params.iterations = 2;
  params.adaptive = false;  // exactly two passes
  params.threads = 1;
  // A one-epoch classifier's scores bunch up: put the threshold at their median, so that both
  // nets and the perturbation run.
  std::vector<float> scores = estimate_normals(cloud, models, params).scores;
  std::nth_element(scores.begin(), scores.begin() + scores.size() / 2, scores.end());
  params.feature_threshold = scores[scores.size() / 2];
  int passes = 0;
  size_t features = 0;
  const PassResult last = filter_point_cloud(cloud, models, params, [&](int, const Points&, const PassResult& pass) {
    ++passes;
    for (uint8_t f : pass.feature) features += f;
  });
  CHECK(passes == 2);
  CHECK(features > 0);
  CHECK(features < 2 * cloud.size());
  REQUIRE(cloud.size() == noisy.size());
  REQUIRE(last.normals.size() == noisy.size());
  double largest_move = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    CHECK(last.normals[i].norm() == Approx(1.0));
    largest_move = std::max(largest_move, (cloud[i] - noisy[i]).norm());
  }
  CHECK(largest_move < 10 * last.r_avg);  // each point stays near where it was: order kept
  PointCloud out;
  out.points = cloud;
  out.normals = last.normals;
  out.set_scalar("quality", last.scores);
  write_point_cloud(dir.file("out.ply"), out);
  const PointCloud back = read_point_cloud(dir.file("out.ply"));
  CHECK(back.points == cloud);
  // The same models in the side-by-side comparison: dfnf scored in both protocols.
  {
    const auto entries = read_manifest(manifest);
    const ResultScorer scorer(find_manifest_entry(entries, "dragknob", 0.01, manifest), dir.file("ds"),
                              std::filesystem::path(test::real_mesh_path("dragknob")).parent_path().string(), 1);
    ComparisonParams compare;
    compare.normal_methods = {"pca"};
    compare.filter_methods = {};
    compare.oracle = false;
    compare.inference = params;
    const CloudComparison c = compare_methods(scorer, noisy, &models, compare);
    REQUIRE(c.find("dfnf", "normals"));
    REQUIRE(c.find("dfnf", "filter"));
    CHECK(c.find("dfnf", "normals")->report.has_labels);
    CHECK(c.find("dfnf", "filter")->iterations.size() == 2);
  }
  // Noise-adaptive filtering: no point moves further than max_shift·σ̂ from where it started, and
  // a pass that moves the points by less than stop_shift·σ̂ ends it, saying why.
  {
    InferenceParams adaptive = params;
    adaptive.adaptive = true;
    adaptive.iterations = 3;
    adaptive.max_shift = 1.0;
    adaptive.total_shift = 0;  // the budget is tested below
    Points capped = noisy;
    std::vector<int> seen;
    const PassResult pass = filter_point_cloud(capped, models, adaptive, [&](int k, const Points&, const PassResult& p) {
      seen.push_back(k);
      CHECK(p.noise > 0);
    });
    REQUIRE(pass.noise > 0.2 * pass.r_avg);  // 1 % noise is about r_avg here
    double farthest = 0;
    for (size_t i = 0; i < noisy.size(); ++i) farthest = std::max(farthest, (capped[i] - noisy[i]).norm());
    CHECK(farthest <= adaptive.max_shift * pass.noise * (1 + 1e-9));
    CHECK(farthest > 0.5 * adaptive.max_shift * pass.noise);
    CHECK_FALSE(pass.stopped.empty());
    adaptive.stop_shift = 1e9;  // every pass moves less than this: one pass
    Points once = noisy;
    seen.clear();
    // Progress: it only grows, passes 1 then 2 (the final normals) once the first pass ends it.
    std::vector<double> overall;
    std::vector<int> planned;
    std::set<std::string> stages;
    const PassResult first = filter_point_cloud(
        once, models, adaptive, [&](int k, const Points&, const PassResult&) { seen.push_back(k); }, nullptr,
        [&](int pass, int passes, const char* stage, double fraction) {
          overall.push_back(pass - 1 + fraction);
          planned.push_back(passes);
          stages.insert(stage);
          CHECK(fraction >= 0);
          CHECK(fraction <= 1);
        });
    CHECK(seen == std::vector<int>{1});
    REQUIRE(overall.size() > 4);
    CHECK(std::is_sorted(overall.begin(), overall.end()));
    CHECK(overall.back() == 2.0);  // the end of pass 2 of 2
    CHECK(planned.front() == 4);   // 3 passes planned, + the final normals
    CHECK(planned.back() == 2);
    CHECK(stages == std::set<std::string>{"classify", "normals", "voting", "update"});
    CHECK_THAT(first.stopped, Contains("pass 1 moved"));
    CHECK(once != noisy);
    // A budget on the RMS distance from the input: the pass that crosses it is scaled back onto
    // it, and ends filtering, saying so.
    adaptive.stop_shift = 0;
    adaptive.max_shift = 100;
    adaptive.total_shift = 0.3;
    // Filters `cloud` with `adaptive`, recording the passes in `seen`.
    const auto filter_counting = [&](Points& cloud) {
      seen.clear();
      return filter_point_cloud(cloud, models, adaptive, [&](int k, const Points&, const PassResult&) { seen.push_back(k); });
    };
    Points budgeted = noisy;
    const PassResult held = filter_counting(budgeted);
    double sum = 0;
    for (size_t i = 0; i < noisy.size(); ++i) sum += (budgeted[i] - noisy[i]).squaredNorm();
    CHECK(std::sqrt(sum / noisy.size()) == Approx(adaptive.total_shift * held.noise).epsilon(1e-6));
    CHECK(seen == std::vector<int>{1});  // 1 % noise moves the points past 0.3 σ̂ in one pass
    CHECK_THAT(held.stopped, Contains("from the input, past 0.3"));
    // Without the budget every pass runs here, and the last says so.
    adaptive.total_shift = 0;
    Points every = noisy;
    const PassResult all = filter_counting(every);
    CHECK(seen == std::vector<int>{1, 2, 3});
    CHECK_THAT(all.stopped, Contains("the most passes"));
    adaptive.total_shift = -1;
    REQUIRE_THROWS_WITH(filter_point_cloud(budgeted, models, adaptive), Contains("total_shift"));
    adaptive.total_shift = 0;
    // The update's neighbours follow the noise, from pass 1's σ̂ and r_avg: all of update.k from
    // full_update_noise·r_avg up, in proportion below it, and never fewer than the floor.
    double first_noise = 0, first_r_avg = 0;
    const auto update_ks = [&](double full_update_noise, std::vector<int>& ks) {
      adaptive.full_update_noise = full_update_noise;
      Points cloud = noisy;
      ks.clear();
      filter_point_cloud(cloud, models, adaptive, [&](int k, const Points&, const PassResult& p) {
        ks.push_back(p.update_k);
        if (k > 1) return;
        CHECK(p.update_k == noise_adapted_update_k(adaptive, p.noise, p.r_avg));
        first_noise = p.noise;
        first_r_avg = p.r_avg;
      });
      return cloud;
    };
    std::vector<int> full_ks, floor_ks, half_ks;
    const Points all_k = update_ks(0, full_ks);  // 0: update.k always
    CHECK(full_ks == std::vector<int>(3, adaptive.update.k));
    const Points fewest = update_ks(100, floor_ks);
    CHECK(floor_ks == std::vector<int>(3, kMinAdaptiveUpdateK));
    CHECK(fewest != all_k);
    update_ks(2 * first_noise / first_r_avg, half_ks);  // σ̂ is half the full noise: half of k
    CHECK(half_ks == std::vector<int>(3, adaptive.update.k / 2));
    adaptive.full_update_noise = -1;
    REQUIRE_THROWS_WITH(filter_point_cloud(budgeted, models, adaptive), Contains("full_update_noise"));
  }
  // Excluded points (outliers) stay in order and only join the filtered surface at the end; the
  // rest is filtered without them.
  {
    Points partly = noisy;
    std::vector<uint8_t> exclude(noisy.size(), 0);
    for (size_t i = 0; i < exclude.size(); i += 50) exclude[i] = 1;
    const PassResult pass = filter_point_cloud_excluding(partly, exclude, models, params);
    REQUIRE(partly.size() == noisy.size());
    REQUIRE(pass.normals.size() == noisy.size());
    size_t moved = 0;
    for (size_t i = 0; i < noisy.size(); ++i) {
      if (exclude[i]) {
        CHECK((partly[i] - noisy[i]).norm() < 5 * pass.r_avg);
        CHECK(pass.feature[i] == 0);
      } else {
        moved += partly[i] != noisy[i];
      }
      CHECK(pass.normals[i].norm() == Approx(1.0));
    }
    CHECK(moved > noisy.size() / 2);
  }
  // The bad-input matrix rows of the pipeline: a clear error or a sensible result, never a crash.
  {
    InferenceParams quick = params;
    quick.iterations = 1;
    for (size_t count : {1, 2, 5, 10}) {
      INFO(count << " points");
      Points few(noisy.begin(), noisy.begin() + count);
      REQUIRE_THROWS_WITH(filter_point_cloud(few, models, quick), Contains("points"));
    }
    Points same(500, Vec3(1, 2, 3));
    REQUIRE_THROWS_WITH(filter_point_cloud(same, models, quick), Contains("coincide"));
    Points line;
    for (int k = 0; k < 500; ++k) line.emplace_back(0.01 * k, 0.02 * k, -0.005 * k);
    try {  // a degenerate patch: either a clear error or unit normals for every point
      const PassResult pass = filter_point_cloud(line, models, quick);
      for (const Vec3& n : pass.normals) CHECK(n.norm() == Approx(1.0));
    } catch (const Error& e) {
      CHECK_THAT(e.what(), Contains("collinear") || Contains("degenerate") || Contains("points"));
    }
    // Georeferenced: an offset of 1e6 changes nothing that matters.
    Points here = noisy, there = noisy;
    for (Vec3& p : there) p += Vec3(1e6, -2e6, 5e5);
    InferenceParams normals_only = params;
    normals_only.move_points = false;
    const PassResult a = filter_point_cloud(here, models, normals_only);
    const PassResult b = filter_point_cloud(there, models, normals_only);
    size_t same_normal = 0;
    for (size_t i = 0; i < a.normals.size(); ++i) same_normal += std::abs(a.normals[i].dot(b.normals[i])) > std::cos(0.01);
    CHECK(same_normal > 0.99 * a.normals.size());
  }
  // The thread count does not change the result (up to float rounding inside the networks).
  {
    InferenceParams one = params, two = params;
    one.threads = 1;
    two.threads = 2;
    one.move_points = two.move_points = false;
    Points a = noisy, b = noisy;
    const PassResult p1 = filter_point_cloud(a, models, one);
    const PassResult p2 = filter_point_cloud(b, models, two);
    size_t same_label = 0;
    double worst = 0;
    for (size_t i = 0; i < noisy.size(); ++i) {
      same_label += p1.feature[i] == p2.feature[i];
      if (p1.feature[i] == p2.feature[i])
        worst = std::max(worst, std::acos(std::min(1.0, std::abs(p1.normals[i].dot(p2.normals[i])))));
    }
    CHECK(same_label >= noisy.size() - 2);  // only a score within rounding of the threshold may flip
    CHECK(worst < 1e-3);
  }
  // Normals only: one pass, positions untouched.
  Points still = noisy;
  params.move_points = false;
  filter_point_cloud(still, models, params);
  CHECK(still == noisy);
}

TEST_CASE("a missing or incomplete model folder is a clear error", "[infer][errors]") {
  test::TempDir dir;
  REQUIRE_THROWS_WITH(load_model_set(dir.file("none")), Contains("none") && Contains("model folder not found"));
  std::filesystem::create_directories(dir.file("models/classifier"));
  REQUIRE_THROWS_WITH(load_model_set(dir.file("models")), Contains("classifier/best.pt") && Contains("not found"));
  test::write_text(dir.file("models/classifier/best.pt"), "not a model");
  REQUIRE_THROWS_WITH(load_model_set(dir.file("models")), Contains("not a readable dfnf model"));
}

TEST_CASE("the reported normal of a face pair minimises the expected squared angle", "[infer]") {
  const Vec3 a(1, 0, 0), b(0, 1, 0);
  CHECK((expected_angle_minimizer(a, b, 1.0) - a).norm() < 1e-12);
  CHECK((expected_angle_minimizer(a, b, 0.0) - b).norm() < 1e-12);
  CHECK((expected_angle_minimizer(a, b, 0.5) - Vec3(1, 1, 0).normalized()).norm() < 1e-12);
  // Unoriented: −b is the same face, so the result turns towards +b's line the short way.
  CHECK((expected_angle_minimizer(a, -b, 0.5) - Vec3(1, -1, 0).normalized()).norm() < 1e-12);
  // p = 0.75 turns a by a quarter of the 90°, and that point has the least expected loss.
  const Vec3 n = expected_angle_minimizer(a, b, 0.75);
  CHECK(std::acos(n.dot(a)) == Approx(M_PI / 8));
  auto expected_loss = [&](double t) { return 0.75 * t * t + 0.25 * (M_PI / 2 - t) * (M_PI / 2 - t); };
  CHECK(expected_loss(M_PI / 8) < expected_loss(M_PI / 8 + 0.01));
  CHECK(expected_loss(M_PI / 8) < expected_loss(M_PI / 8 - 0.01));
  CHECK((expected_angle_minimizer(a, Vec3::Zero(), 0.6) - a).norm() < 1e-12);
}

TEST_CASE("a small dense cluster far from the cloud leaves the cloud's normals and noise scale alone", "[infer][slow]") {
  // The shipped models on a noisy cube; 100 near-coincident points ten diagonals away must not
  // change r_avg, the voting's σ̂, the filter's σ̂ or any normal of the cube.
  ModelSet models = load_model_set(std::string(DFNF_SOURCE_DIR) + "/models/default");
  const Points cube = add_gaussian_noise(sample_mesh_by_area(test::make_cube(), {4000, 11}).points, 0.01 * std::sqrt(3.0), 5);
  Points with_cluster = cube;
  for (int i = 0; i < 100; ++i) with_cluster.emplace_back(17.3 + 1e-4 * (i % 10), 1e-4 * (i / 10), 0.0);
  InferenceParams params;
  params.threads = 1;
  const PassResult alone = estimate_normals(cube, models, params);
  const PassResult beside = estimate_normals(with_cluster, models, params);
  CHECK(beside.r_avg == Approx(alone.r_avg).epsilon(1e-12));
  REQUIRE(beside.typical.size() == with_cluster.size());
  for (size_t i = cube.size(); i < with_cluster.size(); ++i) CHECK_FALSE(beside.typical[i]);
  double worst = 0;
  for (size_t i = 0; i < cube.size(); ++i)
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(alone.normals[i].dot(beside.normals[i])))));
  CHECK(worst * 180 / M_PI < 1e-3);
  const double noise_alone = estimate_surface_noise(cube, {}, &alone.typical);
  CHECK(estimate_surface_noise(with_cluster, {}, &beside.typical) == Approx(noise_alone).epsilon(1e-9));
  CHECK(estimate_surface_noise(with_cluster) < 0.999 * noise_alone);  // the cluster's samples, unmasked, lower it
  // Filtering: the same passes, the same stop, the same positions for the cube's points.
  Points filtered_alone = cube, filtered_beside = with_cluster;
  const PassResult last_alone = filter_point_cloud(filtered_alone, models, params);
  const PassResult last_beside = filter_point_cloud(filtered_beside, models, params);
  CHECK(last_beside.stopped == last_alone.stopped);
  double farthest = 0;
  for (size_t i = 0; i < cube.size(); ++i) farthest = std::max(farthest, (filtered_alone[i] - filtered_beside[i]).norm());
  CHECK(farthest < 1e-9 * alone.r_avg);
}

TEST_CASE("a point's normals do not depend on how the maps were batched", "[infer][slow]") {
  // The shipped networks on 600 noisy points of a CAD mesh, in batches of 1024, 7 and 1: a
  // tiled run batches each tile's rows, so its last batch may hold a single map.
  ModelSet models = load_model_set(std::string(DFNF_SOURCE_DIR) + "/models/default");
  const Points clean = sample_mesh_by_area(read_mesh(test::real_mesh_path("fandisk")), {600, 2}).points;
  const Points noisy = add_gaussian_noise(clean, 0.01 * bounding_box_diagonal(clean), 3);
  InferenceParams params;
  params.threads = 1;
  params.batch_size = 1024;
  const PassResult together = estimate_normals(noisy, models, params);
  REQUIRE(std::count(together.feature.begin(), together.feature.end(), 1) > 20);  // both normal nets run
  for (const size_t batch : {size_t(7), size_t(1)}) {
    INFO("batches of " << batch);
    params.batch_size = batch;
    const PassResult apart = estimate_normals(noisy, models, params);
    CHECK(apart.scores == together.scores);
    CHECK(apart.normals == together.normals);
    CHECK(apart.sharp == together.sharp);
  }
}
