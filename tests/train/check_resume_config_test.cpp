#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "train/check_resume_config.h"

#include <catch2/catch.hpp>

#include "core/error.h"
#include "nn/train_config.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
TrainConfig feature_config() {
  return parse_train_configs("models: [feature]\nmodel: {width: 16}\nrun: {output: out}\n", "t.yaml").at(0);
}
}  // namespace

TEST_CASE("resuming with the same network and data definition passes", "[train][config]") {
  TrainConfig config = feature_config();
  const std::string saved = train_config_to_yaml(config);
  config.run.epochs = 300;  // run.* and optimizer.* may change between runs
  config.run.threads = 1;
  config.optimizer.lr = 1e-4;
  CHECK_NOTHROW(check_resume_config(saved, train_config_to_yaml(config), "run/checkpoint.pt"));
}

TEST_CASE("resuming with a changed width, target or radius names the key", "[train][config][errors]") {
  TrainConfig config = feature_config();
  const std::string saved = train_config_to_yaml(config);
  SECTION("model.width") {
    config.resnet.width = 32;
    REQUIRE_THROWS_WITH(check_resume_config(saved, train_config_to_yaml(config), "run/checkpoint.pt"),
                        Contains("run/checkpoint.pt") && Contains("model.width (checkpoint: 16, config: 32)"));
  }
  SECTION("loss.feature_target") {
    config.loss.feature_target = FeatureTarget::Pair;
    REQUIRE_THROWS_WITH(check_resume_config(saved, train_config_to_yaml(config), "c.pt"), Contains("loss.feature_target"));
  }
  SECTION("height_map.radius_scale") {
    config.height_map.radius_scale *= 2;
    REQUIRE_THROWS_WITH(check_resume_config(saved, train_config_to_yaml(config), "c.pt"),
                        Contains("height_map.radius_scale") && !Contains("model.width"));
  }
}
