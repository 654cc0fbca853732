#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "nn/losses.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "ground_truth/point_labels.h"

using namespace dfnf;

TEST_CASE("the weighted l2 loss on hand-computed examples, g at 0, 30 and 90 degrees", "[nn]") {
  // γ = (0.8, 0.2) against γ̃ = (1, 0): ‖γ − γ̃‖² = 0.04 + 0.04 = 0.08.
  const torch::Tensor out = torch::tensor({0.8f, 0.2f, 0.8f, 0.2f, 0.3f, 0.7f}).view({3, 2});
  const torch::Tensor target = torch::tensor({1.0f, 0.0f, 1.0f, 0.0f, 1.0f, 0.0f}).view({3, 2});
  const double g0 = std::exp(1.0 - 4.0 / 3.0), g30 = 1.0, g90 = std::exp(1.0);
  CHECK(classifier_weight(0) == Approx(g0));
  CHECK(classifier_weight(M_PI / 6) == Approx(g30));
  CHECK(classifier_weight(M_PI / 2) == Approx(g90));
  const torch::Tensor weight = torch::tensor({float(g0), float(g30), float(g90)});
  // Third row: (0.3, 0.7) vs (1, 0): 0.49 + 0.49 = 0.98.
  const double expected = (g0 * 0.08 + g30 * 0.08 + g90 * 0.98) / 3;
  CHECK(weighted_l2_loss(out, target, weight).item<double>() == Approx(expected).epsilon(1e-6));
  // A perfect output costs nothing, whatever the weight.
  CHECK(weighted_l2_loss(target, target, weight).item<double>() == 0.0);
}

TEST_CASE("the weighted cross-entropy on a hand-computed example", "[nn]") {
  // Rows (0.8, 0.2) and (0.3, 0.7) against class 0, weights 1 and 2: −(log 0.8 + 2 log 0.3) / 2.
  const torch::Tensor out = torch::tensor({0.8f, 0.2f, 0.3f, 0.7f}).view({2, 2});
  const torch::Tensor target = torch::tensor({1.0f, 0.0f, 1.0f, 0.0f}).view({2, 2});
  const torch::Tensor weight = torch::tensor({1.0f, 2.0f});
  CHECK(weighted_cross_entropy_loss(out, target, weight).item<double>() ==
        Approx(-(std::log(0.8) + 2 * std::log(0.3)) / 2).epsilon(1e-6));
  // A certain wrong answer costs −log 1e-7, not infinity.
  const torch::Tensor wrong = torch::tensor({0.0f, 1.0f}).view({1, 2});
  CHECK(weighted_cross_entropy_loss(wrong, target.slice(0, 0, 1), weight.slice(0, 0, 1)).item<double>() ==
        Approx(-std::log(1e-7)).epsilon(1e-4));
  REQUIRE_THROWS_AS(weighted_cross_entropy_loss(out, target, torch::ones({3})), Error);
}

TEST_CASE("the normal l2 loss on a hand-computed example", "[nn]") {
  const torch::Tensor out = torch::tensor({0.0f, 0.0f, 1.0f, 0.6f, 0.0f, 0.8f}).view({2, 3});
  const torch::Tensor target = torch::tensor({0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f}).view({2, 3});
  // Second row: 0.36 + 0.04 = 0.4; the mean over 2 rows is 0.2.
  CHECK(normal_l2_loss(out, target).item<double>() == Approx(0.2));
  REQUIRE_THROWS_AS(normal_l2_loss(out, target.slice(1, 0, 2)), Error);
}

TEST_CASE("the pair loss ignores the order and the signs of the two normals", "[nn]") {
  const float s = std::sqrt(0.5f);
  // Target: faces (1,0,0) and (0,s,s); the point lies on the first (m = 1).
  const torch::Tensor target = torch::tensor({1.f, 0.f, 0.f, 0.f, s, s, 1.f}).view({1, 7});
  const float big = 30.f;  // a confident logit: the BCE is about e^-30
  const torch::Tensor in_order = torch::tensor({1.f, 0.f, 0.f, 0.f, s, s, big}).view({1, 7});
  const torch::Tensor swapped = torch::tensor({0.f, s, s, 1.f, 0.f, 0.f, -big}).view({1, 7});
  const torch::Tensor flipped = torch::tensor({0.f, -s, -s, -1.f, 0.f, 0.f, -big}).view({1, 7});
  CHECK(pair_normal_loss(in_order, target, 1.0).item<double>() == Approx(0).margin(1e-6));
  CHECK(pair_normal_loss(swapped, target, 1.0).item<double>() == Approx(0).margin(1e-6));
  CHECK(pair_normal_loss(flipped, target, 1.0).item<double>() == Approx(0).margin(1e-6));
  // Without sign invariance the flipped normals cost: in order ‖(−1,−s,−s)‖² + ‖(−1,−s,−s)‖² = 4,
  // swapped ‖2n‖² each = 8; the loss takes the smaller.
  CHECK(pair_normal_loss(flipped, target, 0.0, /*sign_invariant=*/false).item<double>() == Approx(4.0).margin(1e-5));
  // The ordered l2 loss charges the swap: 2·‖(1,-s,-s)‖² = 4.
  CHECK(normal_l2_loss(swapped.slice(1, 0, 6), target.slice(1, 0, 6)).item<double>() == Approx(4.0).margin(1e-5));
  CHECK(pair_matches_in_order(in_order, target).item<bool>());
  CHECK_FALSE(pair_matches_in_order(swapped, target).item<bool>());
}

TEST_CASE("the pair loss's membership follows the matching", "[nn]") {
  const float s = std::sqrt(0.5f);
  const torch::Tensor target = torch::tensor({1.f, 0.f, 0.f, 0.f, s, s, 1.f}).view({1, 7});
  // The swapped output claims its first normal, (0,s,s), is the point's face: wrong.
  const torch::Tensor wrong = torch::tensor({0.f, s, s, 1.f, 0.f, 0.f, 5.f}).view({1, 7});
  const torch::Tensor right = torch::tensor({0.f, s, s, 1.f, 0.f, 0.f, -5.f}).view({1, 7});
  const double bce_wrong = pair_normal_loss(wrong, target, 1.0).item<double>();
  const double bce_right = pair_normal_loss(right, target, 1.0).item<double>();
  CHECK(bce_wrong == Approx(std::log1p(std::exp(5.0))).margin(1e-4));
  CHECK(bce_right == Approx(std::log1p(std::exp(-5.0))).margin(1e-4));
  // An uncertain membership (logit 0) costs ln 2, times the weight.
  const torch::Tensor unsure = torch::tensor({1.f, 0.f, 0.f, 0.f, s, s, 0.f}).view({1, 7});
  CHECK(pair_normal_loss(unsure, target, 0.25).item<double>() == Approx(0.25 * std::log(2.0)).margin(1e-5));
  // Gradients reach every output.
  torch::Tensor x = torch::randn({4, 7}, torch::requires_grad());
  const torch::Tensor t = torch::tensor({1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f}).repeat({4, 1});
  pair_normal_loss(x, t, 0.25).backward();
  CHECK(x.grad().abs().sum(0).gt(0).all().item<bool>());
  CHECK_THROWS_AS(pair_normal_loss(torch::zeros({2, 6}), torch::zeros({2, 7}), 1.0), Error);
}
