#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "infer/pass_stages.h"

#include <catch2/catch.hpp>

using namespace dfnf;

TEST_CASE("the position update's neighbours follow the noise", "[infer]") {
  InferenceParams params;
  params.update.k = 20;
  params.full_update_noise = 0.8;
  const double r_avg = 0.01;
  CHECK(noise_adapted_update_k(params, 0.8 * r_avg, r_avg) == 20);  // at the full noise: all of k
  CHECK(noise_adapted_update_k(params, 2.0 * r_avg, r_avg) == 20);  // never more
  CHECK(noise_adapted_update_k(params, 0.4 * r_avg, r_avg) == 10);  // half the noise, half of k
  CHECK(noise_adapted_update_k(params, 0.5 * r_avg, r_avg) == 13);  // 12.5, rounded
  CHECK(noise_adapted_update_k(params, 0.1 * r_avg, r_avg) == kMinAdaptiveUpdateK);
  CHECK(noise_adapted_update_k(params, 0, r_avg) == kMinAdaptiveUpdateK);  // a clean cloud
  params.update.k = 6;  // a k under the floor is kept as it is
  CHECK(noise_adapted_update_k(params, 0.1 * r_avg, r_avg) == 6);
  params.update.k = 20;
  params.full_update_noise = 0;  // off
  CHECK(noise_adapted_update_k(params, 0.1 * r_avg, r_avg) == 20);
  params.full_update_noise = 0.8;
  params.adaptive = false;  // fixed passes: the configured k
  CHECK(noise_adapted_update_k(params, 0.1 * r_avg, r_avg) == 20);
  params.adaptive = true;
  params.move_points = false;
  CHECK(noise_adapted_update_k(params, 0.1 * r_avg, r_avg) == 20);
}
