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

TEST_CASE("the normal l2 loss on a hand-computed example", "[nn]") {
  const torch::Tensor out = torch::tensor({0.0f, 0.0f, 1.0f, 0.6f, 0.0f, 0.8f}).view({2, 3});
  const torch::Tensor target = torch::tensor({0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f}).view({2, 3});
  // Second row: 0.36 + 0.04 = 0.4; the mean over 2 rows is 0.2.
  CHECK(normal_l2_loss(out, target).item<double>() == Approx(0.2));
  REQUIRE_THROWS_AS(normal_l2_loss(out, target.slice(1, 0, 2)), Error);
}
