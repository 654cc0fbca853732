#include "infer/inference_config.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("configs/infer.yaml holds exactly InferenceParams' defaults", "[infer][config]") {
  const InferenceParams file = load_inference_config(std::string(DFNF_SOURCE_DIR) + "/configs/infer.yaml");
  const InferenceParams d;
  CHECK(file.feature_threshold == d.feature_threshold);
  CHECK(file.iterations == d.iterations);
  CHECK(file.move_points == d.move_points);
  CHECK(file.adaptive == d.adaptive);
  CHECK(file.max_shift == d.max_shift);
  CHECK(file.stop_shift == d.stop_shift);
  CHECK(file.total_shift == d.total_shift);
  CHECK(file.full_update_noise == d.full_update_noise);
  CHECK(file.perturb == d.perturb);
  CHECK(file.batch_size == d.batch_size);
  CHECK(file.vote == d.vote);
  CHECK(file.hedge == d.hedge);
  CHECK(file.no_rival_fallback == d.no_rival_fallback);
  CHECK(file.threads == d.threads);
  CHECK(file.spacing.k == d.spacing.k);
  CHECK(file.spacing.band == d.spacing.band);
  const NormalVotingParams &v = file.voting, &dv = d.voting;
  CHECK(v.radius == dv.radius);
  CHECK(v.fit_radius == dv.fit_radius);
  CHECK(v.fit_normal_sigma == dv.fit_normal_sigma);
  CHECK(v.fit_iterations == dv.fit_iterations);
  CHECK(v.min_fit_weight == dv.min_fit_weight);
  CHECK(v.rival_angle == dv.rival_angle);
  CHECK(v.normal_sigma == dv.normal_sigma);
  CHECK(v.tolerance_scale == dv.tolerance_scale);
  CHECK(v.min_tolerance == dv.min_tolerance);
  CHECK(v.edge_scale == dv.edge_scale);
  CHECK(v.stray_scale == dv.stray_scale);
  CHECK(v.credible_rival == dv.credible_rival);
  CHECK(v.second_face == dv.second_face);
  CHECK(v.exact_noise == dv.exact_noise);
  CHECK(file.update.k == d.update.k);
  CHECK(file.update.iterations == d.update.iterations);
  CHECK(file.update.normal_sigma == d.update.normal_sigma);
  CHECK(file.update.sheet_scale == d.update.sheet_scale);
  CHECK(file.update.min_sheet == d.update.min_sheet);
}

TEST_CASE("an inference config sets what it names and rejects bad keys and values", "[infer][config][errors]") {
  const InferenceParams p = parse_inference_config("inference: {iterations: 2, vote: false}\nupdate: {k: 30}\n", "t.yaml");
  CHECK(p.iterations == 2);
  CHECK_FALSE(p.vote);
  CHECK(p.update.k == 30);
  CHECK(p.update.iterations == InferenceParams().update.iterations);  // missing keys keep their defaults
  CHECK_THROWS_WITH(parse_inference_config("update: {kk: 3}\n", "t.yaml"), Contains("t.yaml") && Contains("kk"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {iterations: 0}\n", "t.yaml"), Contains("inference.iterations"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {feature_threshold: -0.5}\n", "t.yaml"), Contains("feature_threshold"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {max_shift: -1}\n", "t.yaml"), Contains("inference.max_shift"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {total_shift: -1}\n", "t.yaml"), Contains("inference.total_shift"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {full_update_noise: -0.5}\n", "t.yaml"),
                    Contains("inference.full_update_noise"));
  CHECK_THROWS_WITH(parse_inference_config("inference: {residual_noise: 0.06}\n", "t.yaml"),
                    Contains("inference.residual_noise"));  // no longer a key: named, not ignored
  CHECK_THROWS_WITH(parse_inference_config("voting: {credible_rival: -1}\n", "t.yaml"), Contains("voting.credible_rival"));
  CHECK_THROWS_WITH(parse_inference_config("voting: {second_face: -1}\n", "t.yaml"), Contains("voting.second_face"));
  CHECK_THROWS_WITH(parse_inference_config("voting: {rival_angle: 90}\n", "t.yaml"), Contains("voting.rival_angle"));
  CHECK_THROWS_WITH(parse_inference_config("voting: {min_fit_weight: -1}\n", "t.yaml"), Contains("voting.min_fit_weight"));
  CHECK_THROWS_WITH(parse_inference_config("update: {k: many}\n", "t.yaml"), Contains("update.k"));
  CHECK_THROWS_AS(load_inference_config("no/such/infer.yaml"), Error);
}
