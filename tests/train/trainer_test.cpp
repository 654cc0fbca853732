#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "train/trainer.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "core/error.h"
#include "fixtures.h"
#include "train/tiny_training.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("a tiny config trains on a small real mesh and the loss falls", "[train][slow]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"));
  for (ModelKind kind : {ModelKind::Classifier, ModelKind::NonFeatureNormals, ModelKind::FeatureNormals}) {
    TrainConfig c = test::tiny_config(kind, manifest, dir.file(model_kind_name(kind)));
    c.loss.feature_target = FeatureTarget::Pair;  // the feature net learns the unordered pair
    c.run.epochs = 12;
    std::vector<double> losses;
    TrainOptions options;
    options.progress = false;
    options.on_step = [&](long, double loss) { losses.push_back(loss); };
    const TrainResult r = train_model(c, options);
    CHECK(r.finished);
    REQUIRE(losses.size() == 12 * 8);  // 256 patches / 32 per batch, 12 epochs
    double first = 0, last = 0;
    for (int k = 0; k < 8; ++k) {
      first += losses[k];
      last += losses[losses.size() - 1 - k];
    }
    INFO(model_kind_name(kind) << ": first 8 steps " << first / 8 << ", last 8 steps " << last / 8);
    // The classifier's weighted l2 loss starts near its prior (outputs ≈ (½, ½)) and falls
    // slowly on this tiny set; the normal nets' losses fall fast.
    CHECK(last < (kind == ModelKind::Classifier ? 0.92 : 0.6) * first);
    if (kind == ModelKind::FeatureNormals) {
      const EpochMetrics& m = r.state.history.back();
      CHECK(m.pair_rms_angle_deg > 0);
      CHECK(m.membership_accuracy > 0);
      CHECK(m.pair_rms_angle_deg < r.state.history.front().pair_rms_angle_deg);
    }
    if (kind == ModelKind::Classifier) CHECK(r.state.history.back().threshold > 0);
    for (const char* file : {"checkpoint.pt", "best.pt", "metrics.csv", "loss.png", "config.yaml"})
      CHECK(std::filesystem::exists(dir.file(model_kind_name(kind) + "/" + file)));
    CHECK(r.state.history.size() == 12);
  }
}

TEST_CASE("resuming after a checkpoint gives the same next-step loss as an uninterrupted run", "[train][slow]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"));
  for (ModelKind kind : {ModelKind::Classifier, ModelKind::FeatureNormals}) {
    INFO(model_kind_name(kind));
    // Uninterrupted: 13 steps (epoch 1 has 8, so step 13 is mid-way through epoch 2).
    TrainConfig straight = test::tiny_config(kind, manifest, dir.file("straight"));
    straight.run.max_steps = 13;
    std::vector<double> a;
    TrainOptions options;
    options.progress = false;
    options.on_step = [&](long, double loss) { a.push_back(loss); };
    train_model(straight, options);
    REQUIRE(a.size() == 13);
    // Interrupted after 11 steps, then resumed for 2 more.
    TrainConfig first = test::tiny_config(kind, manifest, dir.file("resumed"));
    first.run.max_steps = 11;
    std::vector<double> b;
    options.on_step = [&](long, double loss) { b.push_back(loss); };
    const TrainResult stopped = train_model(first, options);
    CHECK(stopped.interrupted);
    first.run.max_steps = 2;
    options.resume = true;
    const TrainResult resumed = train_model(first, options);
    REQUIRE(b.size() == 13);
    CHECK(resumed.state.global_step == 13);
    for (size_t k = 0; k < a.size(); ++k) CHECK(b[k] == Approx(a[k]).epsilon(1e-6));
    std::filesystem::remove_all(dir.file("straight"));
    std::filesystem::remove_all(dir.file("resumed"));
  }
}

TEST_CASE("a checkpoint of another model kind is refused", "[train][errors]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 1000);
  TrainConfig c = test::tiny_config(ModelKind::Classifier, manifest, dir.file("run"));
  c.run.max_steps = 1;
  TrainOptions options;
  options.progress = false;
  train_model(c, options);
  TrainConfig other = test::tiny_config(ModelKind::NonFeatureNormals, manifest, dir.file("run"));
  options.resume = true;
  REQUIRE_THROWS_WITH(train_model(other, options), Contains("checkpoint.pt") && Contains("classifier"));
}

TEST_CASE("the background loader trains on exactly the same batches", "[train]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 2000);
  std::vector<double> losses[2];
  for (int loader_threads : {0, 1}) {
    TrainConfig c = test::tiny_config(ModelKind::Classifier, manifest, dir.file("run" + std::to_string(loader_threads)));
    c.run.loader_threads = loader_threads;  // with threads = 1, torch gets 1 thread either way
    c.run.max_steps = 10;
    TrainOptions options;
    options.progress = false;
    options.on_step = [&](long, double loss) { losses[loader_threads].push_back(loss); };
    train_model(c, options);
  }
  REQUIRE(losses[0].size() == 10);
  CHECK(losses[0] == losses[1]);
}
