#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "infer/tiled_filter.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "infer/model_set.h"
#include "io/read_mesh.h"
#include "filter/statistical_outliers.h"
#include "noise/gaussian_noise.h"
#include "noise/outliers.h"
#include "train/distributed.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

struct Outcome {
  Points points;
  Normals normals;
  std::vector<float> scores;
  std::vector<uint8_t> feature, outlier;
  std::vector<TiledPassSummary> passes;
  size_t tiles = 0, flagged = 0;
};

Outcome run_tiled(const Points& cloud, ModelSet& models, const InferenceParams& params, const std::string& folder,
                  size_t tile_points, const OutlierParams* outliers = nullptr) {
  Distributed single;
  TiledRunParams run;
  run.tile_points = tile_points;
  run.folder = folder;
  Outcome out;
  TiledFilter tiled(single, run, params);
  tiled.load(cloud);
  out.tiles = tiled.tiles();
  if (outliers) out.flagged = tiled.exclude_outliers(*outliers);
  tiled.run(models, [&](int, const TiledPassSummary& pass) { out.passes.push_back(pass); });
  tiled.read_rows(0, cloud.size(), out.points, out.normals, out.scores, out.feature, &out.outlier);
  // Read again in chunks, as an output is written: the same rows.
  Points points;
  Normals normals;
  std::vector<float> scores;
  std::vector<uint8_t> feature;
  for (size_t first = 0; first < cloud.size(); first += 777) {
    const size_t count = std::min<size_t>(777, cloud.size() - first);
    tiled.read_rows(first, count, points, normals, scores, feature);
    for (size_t i = 0; i < count; ++i) {
      CHECK(points[i] == out.points[first + i]);
      CHECK(normals[i] == out.normals[first + i]);
      CHECK(scores[i] == out.scores[first + i]);
    }
  }
  return out;
}

// `count` area samples of fandisk (seed `seed`), and the diagonal of their bounding box.
Points fandisk_samples(size_t count, uint64_t seed, double& diagonal) {
  const Points clean = sample_mesh_by_area(read_mesh(test::real_mesh_path("fandisk")), {count, seed}).points;
  Vec3 low = clean[0], high = clean[0];
  for (const Vec3& p : clean) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  diagonal = (high - low).norm();
  return clean;
}

// The distance between two unit normals up to sign (an angle in radians, for small ones).
double normal_gap(const Vec3& a, const Vec3& b) { return std::min((a - b).norm(), (a + b).norm()); }

}  // namespace

TEST_CASE("tiles with halos give every point the untiled result", "[infer][tiles][slow]") {
  // The shipped models on 8,000 noisy points of a CAD mesh, in tiles of at most 2,000.
  ModelSet models = load_model_set(std::string(DFNF_SOURCE_DIR) + "/models/default");
  double diagonal = 0;
  const Points clean = fandisk_samples(8000, 3, diagonal);
  const Points noisy = add_gaussian_noise(clean, 0.01 * diagonal, 4);
  test::TempDir dir;
  InferenceParams params;
  params.threads = 1;
  params.iterations = 3;

  for (const int run : {0, 1}) {
    const bool move = run > 0;
    INFO((move ? "filtering" : "normals only"));
    params.move_points = move;
    Points untiled = noisy;
    int untiled_passes = 0;
    std::string stopped;
    double first_r_avg = 0;
    const PassResult whole = filter_point_cloud(untiled, models, params, [&](int, const Points&, const PassResult& pass) {
      if (++untiled_passes == 1) first_r_avg = pass.r_avg;
      stopped = pass.stopped;
    });
    const std::string folder = "run" + std::to_string(run);
    const Outcome tiled = run_tiled(noisy, models, params, dir.file(folder), 2000);
    CHECK(tiled.tiles == 4);
    CHECK(static_cast<int>(tiled.passes.size()) == untiled_passes);
    CHECK(tiled.passes.back().stopped == stopped);
    if (run == 2) CHECK_THAT(stopped, Contains("pass 1 left noise"));
    CHECK(tiled.passes.front().r_avg == Approx(first_r_avg).epsilon(1e-12));
    size_t same_label = 0;
    double worst_angle = 0, worst_move = 0, worst_score = 0;
    for (size_t i = 0; i < noisy.size(); ++i) {
      same_label += tiled.feature[i] == whole.feature[i];
      worst_angle = std::max(worst_angle, normal_gap(tiled.normals[i], whole.normals[i]));
      worst_move = std::max(worst_move, (tiled.points[i] - untiled[i]).norm());
      worst_score = std::max(worst_score, static_cast<double>(std::abs(tiled.scores[i] - whole.scores[i])));
    }
    INFO("worst normal " << worst_angle << " rad, worst position " << worst_move / whole.r_avg << " r_avg, worst score "
                        << worst_score);
    CHECK(same_label == noisy.size());
    // The same bits: the passes would amplify a difference in the last bit (infer/tiled_filter.h).
    CHECK(worst_angle == 0);
    CHECK(worst_move == 0);
    CHECK(worst_score == 0);
    if (!move) CHECK(tiled.points == noisy);
    CHECK_FALSE(std::filesystem::exists(dir.file(folder)));  // the tiles are removed
  }
}

TEST_CASE("tiles leave statistical outliers out as the whole cloud does", "[infer][tiles][slow]") {
  // 6,000 noisy points of a CAD mesh, 2 % of them thrown 5 % of the diagonal off, in tiles of
  // at most 1,500; two passes.
  ModelSet models = load_model_set(std::string(DFNF_SOURCE_DIR) + "/models/default");
  double diagonal = 0;
  const Points clean = fandisk_samples(6000, 5, diagonal);
  Points noisy = add_gaussian_noise(clean, 0.01 * diagonal, 6);
  add_outliers(noisy, 0.02, 0.05 * diagonal, 7);
  OutlierParams outliers;
  outliers.threads = 1;
  const std::vector<uint8_t> flags = flag_statistical_outliers(noisy, outliers);
  const size_t flagged = static_cast<size_t>(std::count(flags.begin(), flags.end(), 1));
  REQUIRE(flagged > 20);
  test::TempDir dir;
  InferenceParams params;
  params.threads = 1;
  params.iterations = 2;
  Points untiled = noisy;
  const PassResult whole = filter_point_cloud_excluding(untiled, flags, models, params);
  const Outcome tiled = run_tiled(noisy, models, params, dir.file("outliers"), 1500, &outliers);
  CHECK(tiled.tiles == 4);
  CHECK(tiled.flagged == flagged);
  CHECK(tiled.outlier == flags);
  size_t same_label = 0, moved_outliers = 0;
  double worst_angle = 0, worst_move = 0;
  for (size_t i = 0; i < noisy.size(); ++i) {
    same_label += tiled.feature[i] == whole.feature[i];
    worst_angle = std::max(worst_angle, normal_gap(tiled.normals[i], whole.normals[i]));
    worst_move = std::max(worst_move, (tiled.points[i] - untiled[i]).norm());
    moved_outliers += flags[i] && (untiled[i] - noisy[i]).norm() > 0.01 * diagonal;
  }
  INFO("worst normal " << worst_angle << " rad, worst position " << worst_move / whole.r_avg << " r_avg");
  CHECK(same_label == noisy.size());
  CHECK(worst_angle == 0);
  CHECK(worst_move == 0);
  CHECK(moved_outliers > flagged / 2);  // the outliers were put back onto the surface
}

TEST_CASE("tiled runs check their parameters", "[infer][tiles][errors]") {
  Distributed single;
  test::TempDir dir;
  TiledRunParams run;
  run.folder = dir.file("tiles");
  run.tile_points = 10;
  REQUIRE_THROWS_WITH(TiledFilter(single, run, {}), Contains("tile_points") && Contains("1000"));
  run.tile_points = 1000;
  {
    TiledFilter tiled(single, run, {});
    REQUIRE_THROWS_WITH(tiled.load({}), Contains("empty"));
  }
  // A folder that holds a file of the user's is refused, and the file left alone.
  std::filesystem::create_directories(dir.file("tiles"));
  test::write_text(dir.file("tiles/t0.position"), "mine");
  REQUIRE_THROWS_WITH(TiledFilter(single, run, {}), Contains("tiles") && Contains("new or empty"));
  CHECK(std::filesystem::exists(dir.file("tiles/t0.position")));
}
