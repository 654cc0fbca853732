// The inference options that dfnf-infer and dfnf-compare share (infer/inference_options.h):
// a config file sets the defaults, the command line overrides it, and the switches turn
// stages off.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "fixtures.h"
#include "inference_options.h"

namespace {

struct Parsed {
  dfnf::InferenceParams params;
  dfnf::InferenceOptions options;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "dfnf-test");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const int argc = static_cast<int>(argv.size());
  Parsed out;
  out.params = out.options.preload(argc, argv.data());
  CLI::App app;
  out.options.add_to(app, out.params, "kappa");
  app.parse(argc, argv.data());
  out.options.apply(app, out.params);
  return out;
}

}  // namespace

TEST_CASE("inference options: the config sets the defaults, the command line overrides them", "[infer][config]") {
  dfnf::test::TempDir dir;
  const std::string config = dir.file("infer.yaml");
  dfnf::test::write_text(config, "inference:\n  iterations: 3\n  vote: false\n  feature_threshold: 0.5\n"
                                 "voting:\n  rival_angle: 40\n");
  const dfnf::InferenceParams defaults;

  const Parsed plain = parse({});
  CHECK(plain.params.iterations == defaults.iterations);
  CHECK(plain.params.adaptive);
  CHECK(plain.params.vote);
  CHECK(plain.params.perturb);
  CHECK(plain.params.hedge);
  CHECK(plain.params.no_rival_fallback);

  const Parsed file = parse({"--config", config});
  CHECK(file.params.iterations == 3);
  CHECK(file.params.adaptive);       // a config's iterations stay an upper bound
  CHECK_FALSE(file.params.vote);     // no switch given: the file's value holds
  CHECK(file.params.feature_threshold == 0.5);
  CHECK(file.params.voting.rival_angle == 40.0);

  const Parsed both = parse({"--config=" + config, "-k", "2", "--threshold", "0.7", "--no-perturb", "--sharp-normals",
                             "--no-fallback"});
  CHECK(both.params.iterations == 2);
  CHECK_FALSE(both.params.adaptive);  // -k given: exactly that many passes
  CHECK(both.params.feature_threshold == 0.7);
  CHECK_FALSE(both.params.perturb);
  CHECK_FALSE(both.params.hedge);
  CHECK_FALSE(both.params.no_rival_fallback);
  CHECK(both.params.voting.rival_angle == 40.0);

  dfnf::test::write_text(dir.file("bad.yaml"), "voting:\n  rival_angle: 95\n");
  CHECK_THROWS_AS(parse({"--config", dir.file("bad.yaml")}), dfnf::Error);
  CHECK_THROWS_WITH(parse({"--config", dir.file("bad.yaml")}), Catch::Contains("rival_angle"));
}
