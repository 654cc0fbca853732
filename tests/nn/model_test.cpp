#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "nn/model.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("network output shapes", "[nn]") {
  torch::NoGradGuard no_grad;
  Model classifier(ModelKind::Classifier);
  const torch::Tensor scores = classifier.forward(torch::randn({5, 1, 32, 32}));
  REQUIRE(scores.sizes() == torch::IntArrayRef({5, 2}));
  CHECK(torch::allclose(scores.sum(1), torch::ones({5})));  // softmax: a + b = 1, so ϖ = a
  CHECK(torch::allclose(LeNetImpl::score(scores), scores.select(1, 0)));
  for (const char* stem : {"cifar", "imagenet"})
    for (int size : {48, 32}) {
      ResNetOptions o;
      o.stem = stem;
      o.width = 8;
      o.input_size = size;
      Model feature(ModelKind::FeatureNormals, o), nonfeature(ModelKind::NonFeatureNormals, o);
      feature.module().eval();
      nonfeature.module().eval();
      CHECK(feature.forward(torch::randn({3, 1, size, size})).sizes() == torch::IntArrayRef({3, 6}));
      CHECK(nonfeature.forward(torch::randn({3, 1, size, size})).sizes() == torch::IntArrayRef({3, 3}));
    }
}

TEST_CASE("a ResNet classifier takes the normal nets' maps and keeps LeNet's softmax contract", "[nn]") {
  torch::NoGradGuard no_grad;
  ResNetOptions o;
  o.stem = "imagenet";
  o.width = 8;
  o.input_size = 48;
  Model classifier(ModelKind::Classifier, o, ClassifierNet::ResNet);
  classifier.module().eval();
  CHECK(classifier.input_size() == 48);
  CHECK(classifier.outputs() == 2);
  const torch::Tensor scores = classifier.forward(torch::randn({4, 1, 48, 48}));
  REQUIRE(scores.sizes() == torch::IntArrayRef({4, 2}));
  CHECK(torch::allclose(scores.sum(1), torch::ones({4})));
  CHECK(parse_classifier_net("resnet", "k") == ClassifierNet::ResNet);
  CHECK(classifier_net_name(ClassifierNet::LeNet) == "lenet");
  CHECK_THROWS_WITH(parse_classifier_net("vgg", "cpu.yaml:7 model.classifier_net"),
                    Contains("cpu.yaml:7") && Contains("lenet or resnet"));
}

TEST_CASE("networks reject wrong shapes and options clearly", "[nn][errors]") {
  Model classifier(ModelKind::Classifier);
  REQUIRE_THROWS_WITH(classifier.forward(torch::randn({2, 1, 48, 48})), Contains("32×32"));
  ResNetOptions bad;
  bad.stem = "vgg";
  REQUIRE_THROWS_WITH(Model(ModelKind::FeatureNormals, bad), Contains("'vgg'"));
}

TEST_CASE("module names are stable: they are the checkpoint format", "[nn]") {
  Model classifier(ModelKind::Classifier);
  std::vector<std::string> names;
  for (const auto& p : classifier.module().named_parameters()) names.push_back(p.key());
  CHECK(names == std::vector<std::string>{"c1.weight", "c1.bias", "c3.weight", "c3.bias", "c5.weight", "c5.bias",
                                          "f6.weight", "f6.bias", "output.weight", "output.bias"});
  ResNetOptions o;
  o.width = 4;
  Model feature(ModelKind::FeatureNormals, o);
  const auto params = feature.module().named_parameters();
  CHECK(params.contains("conv1.weight"));
  CHECK(params.contains("layer2.0.downsample.0.weight"));
  CHECK(params.contains("layer4.1.bn2.bias"));
  CHECK(params.contains("fc.weight"));
}

TEST_CASE("folding the batch norms changes a ResNet's outputs only by float rounding", "[nn]") {
  torch::manual_seed(3);
  for (const char* stem : {"imagenet", "cifar"}) {
    ResNetOptions o;
    o.stem = stem;
    o.width = 8;
    o.input_size = 32;
    Model model(ModelKind::FeatureNormals, o);
    // Running statistics and affine parameters far from their initial 0, 1, 1, 0, as after training.
    {
      torch::NoGradGuard no_grad;
      for (auto& buffer : model.module().named_buffers()) {
        if (buffer.key().find("running_mean") != std::string::npos) buffer.value().uniform_(-0.5, 0.5);
        if (buffer.key().find("running_var") != std::string::npos) buffer.value().uniform_(0.2, 3.0);
      }
      for (auto& p : model.module().named_parameters())
        if (p.key().find("bn") != std::string::npos || p.key().find("downsample.1") != std::string::npos) p.value().uniform_(0.5, 1.5);
    }
    model.module().eval();
    const torch::Tensor maps = torch::randn({16, 1, 32, 32});
    torch::NoGradGuard no_grad;
    const torch::Tensor plain = model.forward(maps);
    model.prepare_for_inference();
    const torch::Tensor folded = model.forward(maps);
    INFO(stem);
    CHECK((folded - plain).abs().max().item<float>() < 1e-4f * plain.abs().max().item<float>());
    model.module().train();
    REQUIRE_THROWS_WITH(model.forward(maps), Catch::Matchers::Contains("inference only"));
  }
}
