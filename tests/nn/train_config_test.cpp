#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "nn/train_config.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("a config names its models, with shared sections and per-model overrides", "[train][config]") {
  const auto configs = parse_train_configs(
      "models: [classifier, feature]\nmodel: {stem: imagenet, width: 16}\nrun: {epochs: 100, output: out}\n"
      "feature:\n  run: {epochs: 300}\n  model: {width: 32}\n  height_map: {frame_center: centroid}\n",
      "t.yaml");
  REQUIRE(configs.size() == 2);
  CHECK(configs[0].kind == ModelKind::Classifier);
  CHECK(configs[0].run.epochs == 100);
  CHECK(configs[0].run.output == "out/classifier");
  CHECK(configs[1].kind == ModelKind::FeatureNormals);
  CHECK(configs[1].run.epochs == 300);
  CHECK(configs[1].resnet.width == 32);
  CHECK(configs[1].resnet.stem == "imagenet");
  CHECK(configs[1].outputs() == 6);
  CHECK(configs[0].height_map.frame_center == FrameCenter::Point);  // the paper's, by default
  CHECK(configs[1].height_map.frame_center == FrameCenter::Centroid);
  CHECK(configs[1].data.residual_noise_scale == 0);  // no residual-noise copies by default
  // The resolved YAML reads back to the same config.
  const auto back = parse_train_configs(train_config_to_yaml(configs[1]), "resolved");
  REQUIRE(back.size() == 1);
  CHECK(back[0].run.output == "out/feature");
  CHECK(back[0].resnet.width == 32);
  CHECK(back[0].run.epochs == 300);
  CHECK(back[0].height_map.frame_center == FrameCenter::Centroid);
}

TEST_CASE("a ResNet classifier reads back, takes the ResNet's input size and two outputs", "[train][config]") {
  const auto configs = parse_train_configs(
      "models: [classifier]\nmodel: {stem: imagenet, width: 16, input_size: 48}\n"
      "classifier:\n  model: {classifier_net: resnet}\n", "t.yaml");
  REQUIRE(configs.size() == 1);
  CHECK(configs[0].classifier_net == ClassifierNet::ResNet);
  CHECK(configs[0].input_size() == 48);
  CHECK(configs[0].outputs() == 2);
  const auto back = parse_train_configs(train_config_to_yaml(configs[0]), "resolved");
  CHECK(back[0].classifier_net == ClassifierNet::ResNet);
  CHECK(back[0].loss.classifier == ClassifierLoss::L2);  // the paper's loss by default
  const auto entropy = parse_train_configs("models: [classifier]\nloss: {classifier: cross_entropy}\n", "t.yaml");
  CHECK(entropy[0].loss.classifier == ClassifierLoss::CrossEntropy);
  CHECK(parse_train_configs(train_config_to_yaml(entropy[0]), "resolved")[0].loss.classifier == ClassifierLoss::CrossEntropy);
  REQUIRE_THROWS_WITH(parse_train_configs("loss: {classifier: hinge}\n", "t.yaml"),
                      Contains("loss.classifier") && Contains("hinge"));
  CHECK(parse_train_configs("models: [classifier]\n", "t.yaml")[0].input_size() == 32);  // LeNet, the paper's
  REQUIRE_THROWS_WITH(parse_train_configs("model: {classifier_net: vgg}\n", "t.yaml"),
                      Contains("model.classifier_net") && Contains("vgg"));
}

TEST_CASE("bad training configs give errors naming the key", "[train][config][errors]") {
  REQUIRE_THROWS_WITH(parse_train_configs("run:\n  epoch: 3\n", "t.yaml"), Contains("'run.epoch'") && Contains("line 2"));
  REQUIRE_THROWS_WITH(parse_train_configs("models: [classifier]\nfeature: {run: {epochs: 3}}\n", "t.yaml"),
                      Contains("'feature'"));
  REQUIRE_THROWS_WITH(parse_train_configs("run: {batch_size: many}\n", "t.yaml"), Contains("'run.batch_size'") && Contains("integer"));
  REQUIRE_THROWS_WITH(parse_train_configs("models: [classifer]\n", "t.yaml"), Contains("classifer"));
  REQUIRE_THROWS_WITH(parse_train_configs("models: [feature]\nmodel: {stem: vgg}\n", "t.yaml"), Contains("vgg"));
  REQUIRE_THROWS_WITH(parse_train_configs("optimizer: {lr: -1}\n", "t.yaml"), Contains("'optimizer.lr'"));
  REQUIRE_THROWS_WITH(parse_train_configs("height_map: {frame_center: middle}\n", "t.yaml"),
                      Contains("height_map.frame_center") && Contains("middle"));
  REQUIRE_THROWS_WITH(parse_train_configs("models: [nonfeature]\nnonfeature:\n  data: {residual_noise_scale: 1.5}\n", "t.yaml"),
                      Contains("nonfeature.data.residual_noise_scale") && Contains("line 3") && Contains("[0, 1)"));
  const auto residual = parse_train_configs("models: [nonfeature]\nnonfeature: {data: {residual_noise_scale: 0.2}}\n", "t.yaml");
  CHECK(residual[0].data.residual_noise_scale == 0.2);
  CHECK(parse_train_configs(train_config_to_yaml(residual[0]), "resolved")[0].data.residual_noise_scale == 0.2);
  CHECK(residual[0].data.residual_noise_share == 0.5);  // copies take half of a mesh's patches by default
  REQUIRE_THROWS_WITH(parse_train_configs("models: [nonfeature]\nnonfeature:\n  data: {residual_noise_share: 0}\n", "t.yaml"),
                      Contains("nonfeature.data.residual_noise_share") && Contains("line 3") && Contains("(0, 1]"));
  const auto share = parse_train_configs(
      "models: [nonfeature]\nnonfeature: {data: {residual_noise_scale: 0.2, residual_noise_share: 0.25}}\n", "t.yaml");
  CHECK(parse_train_configs(train_config_to_yaml(share[0]), "resolved")[0].data.residual_noise_share == 0.25);
  CHECK_FALSE(share[0].data.residual_noise_featured_only);  // every mesh gets copies by default
  REQUIRE_THROWS_WITH(parse_train_configs("models: [nonfeature]\nnonfeature:\n  data: {residual_noise_meshes: cad}\n", "t.yaml"),
                      Contains("nonfeature.data.residual_noise_meshes") && Contains("line 3") && Contains("with_features"));
  const auto featured = parse_train_configs(
      "models: [nonfeature]\nnonfeature: {data: {residual_noise_scale: 0.2, residual_noise_meshes: with_features}}\n", "t.yaml");
  CHECK(featured[0].data.residual_noise_featured_only);
  CHECK(parse_train_configs(train_config_to_yaml(featured[0]), "resolved")[0].data.residual_noise_featured_only);
}

TEST_CASE("the shipped configs load", "[train][config]") {
  for (const char* name : {"tiny", "paper", "cpu"}) {
    INFO(name);
    const auto configs = load_train_configs(std::string(DFNF_SOURCE_DIR) + "/configs/" + name + ".yaml");
    CHECK(configs.size() == 3);
  }
  const auto paper = load_train_configs(std::string(DFNF_SOURCE_DIR) + "/configs/paper.yaml");
  CHECK(paper[0].run.epochs == 100);
  CHECK(paper[1].run.epochs == 300);
  CHECK(paper[1].resnet.stem == "cifar");
  CHECK(paper[1].resnet.width == 64);
  CHECK(paper[2].resnet.input_size == 48);
  CHECK(paper[1].height_map.frame_center == FrameCenter::Point);
  const auto cpu = load_train_configs(std::string(DFNF_SOURCE_DIR) + "/configs/cpu.yaml");
  CHECK(cpu[0].height_map.frame_center == FrameCenter::Point);  // the shipped classifier's
  CHECK(cpu[1].height_map.frame_center == FrameCenter::Point);
  CHECK(cpu[2].height_map.frame_center == FrameCenter::Centroid);
}
