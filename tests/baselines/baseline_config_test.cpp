#include "baselines/baseline_config.h"

#include <catch2/catch.hpp>

#include "baselines/describe_baseline.h"
#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("an empty baseline config keeps every default", "[baselines][config]") {
  const BaselineConfig c = parse_baseline_config("{}", "empty.yaml");
  const BaselineConfig d;
  CHECK(c.normals.pca.k == d.normals.pca.k);
  CHECK(c.filters.pca_update.rounds == 6);
  CHECK(c.filters.pca_update.update.normal_sigma == d.filters.pca_update.update.normal_sigma);
  CHECK(c.filters.lu2018.rounds == 1);
  CHECK(c.filters.lu2018.update.k == 20);
  CHECK(c.filters.lu2018.update.iterations == 10);
}

TEST_CASE("baseline config sections set their method's struct only", "[baselines][config]") {
  const BaselineConfig c = parse_baseline_config(
      "normals:\n  pca: {k: 40}\n  bf: {radius: 3, initial: {k: 30}}\n"
      "filters:\n  pca+update: {rounds: 2, normals: {k: 50}, update: {k: 12, normal_sigma: 0}}\n"
      "  pca+lu2018: {rounds: 3, update: {iterations: 4}}\n  wlop: {radius: 2.5}\n",
      "test.yaml");
  CHECK(c.normals.pca.k == 40);
  CHECK(c.normals.bilateral.radius == 3.0);
  CHECK(c.normals.bilateral.initial.k == 30);
  CHECK(c.normals.bilateral.iterations == 5);  // default kept
  CHECK(c.filters.pca_update.rounds == 2);
  CHECK(c.filters.pca_update.normals.k == 50);
  CHECK(c.filters.pca_update.update.k == 12);
  CHECK(c.filters.pca_update.update.normal_sigma == 0.0);
  CHECK(c.filters.pca_update.update.iterations == 10);
  CHECK(c.filters.bf_update.rounds == 6);  // its own section, untouched
  CHECK(c.filters.bf_update.normals.initial.k == 100);
  CHECK(c.filters.lu2018.rounds == 3);
  CHECK(c.filters.lu2018.update.iterations == 4);
  CHECK(c.filters.lu2018.normals.k == 100);
  CHECK(c.filters.wlop.radius == 2.5);
}

TEST_CASE("the shipped baseline config loads and round-trips through its YAML", "[baselines][config]") {
  const BaselineConfig c = load_baseline_config(std::string(DFNF_SOURCE_DIR) + "/configs/baselines.yaml");
  const std::string yaml = format_baseline_config(c);
  const BaselineConfig again = parse_baseline_config(yaml, "formatted");
  CHECK(format_baseline_config(again) == yaml);
  for (const std::string& m : normal_baseline_names())
    CHECK(describe_normal_baseline(m, again.normals) == describe_normal_baseline(m, c.normals));
  for (const std::string& m : position_baseline_names())
    CHECK(describe_position_baseline(m, again.filters) == describe_position_baseline(m, c.filters));
}

TEST_CASE("the sparse-cloud profiles load, set the filters alone, and use smaller neighbourhoods", "[baselines][config]") {
  const std::string dir = std::string(DFNF_SOURCE_DIR) + "/configs/";
  const BaselineConfig dense = load_baseline_config(dir + "baselines.yaml");
  const BaselineConfig defaults;
  for (const char* name : {"baselines-pts5000.yaml", "baselines-pts2000.yaml"}) {
    INFO(name);
    const BaselineConfig sparse = load_baseline_config(dir + name);
    // No normals section: the estimators keep the struct defaults.
    for (const std::string& m : normal_baseline_names())
      CHECK(describe_normal_baseline(m, sparse.normals) == describe_normal_baseline(m, defaults.normals));
    CHECK(sparse.filters.jet.k < dense.filters.jet.k);
    CHECK(sparse.filters.bilateral.k <= dense.filters.bilateral.k);
    CHECK(sparse.filters.pca_update.normals.k < dense.filters.pca_update.normals.k);
    CHECK(sparse.filters.pca_update.update.k < dense.filters.pca_update.update.k);
  }
}

TEST_CASE("a bad baseline config names the file, key and line", "[baselines][config][errors]") {
  SECTION("unknown method") {
    REQUIRE_THROWS_WITH(parse_baseline_config("filters:\n  rimls: {k: 3}\n", "b.yaml"),
                        Contains("b.yaml") && Contains("'filters.rimls'") && Contains("line 2"));
  }
  SECTION("unknown key in a method") {
    REQUIRE_THROWS_WITH(parse_baseline_config("normals:\n  pca:\n    k: 50\n    knn: 3\n", "b.yaml"),
                        Contains("'normals.pca.knn'") && Contains("line 4"));
  }
  SECTION("the plain update has no weights to set") {
    REQUIRE_THROWS_WITH(parse_baseline_config("filters:\n  pca+lu2018:\n    update: {normal_sigma: 0.3}\n", "b.yaml"),
                        Contains("'filters.pca+lu2018.update.normal_sigma'"));
  }
  SECTION("out of range") {
    REQUIRE_THROWS_WITH(parse_baseline_config("filters:\n  pca+update:\n    rounds: 0\n", "b.yaml"),
                        Contains("'filters.pca+update.rounds'") && Contains("line 3") && Contains("at least 1"));
    REQUIRE_THROWS_WITH(parse_baseline_config("normals:\n  vcm: {offset_radius: -1}\n", "b.yaml"),
                        Contains("'normals.vcm.offset_radius'") && Contains("positive"));
    REQUIRE_THROWS_WITH(parse_baseline_config("normals:\n  pca: {k: 2}\n", "b.yaml"), Contains("'normals.pca.k'"));
  }
  SECTION("wrong type") {
    REQUIRE_THROWS_WITH(parse_baseline_config("filters:\n  wlop: {iterations: many}\n", "b.yaml"),
                        Contains("'filters.wlop.iterations'") && Contains("integer"));
  }
  SECTION("missing file") {
    REQUIRE_THROWS_AS(load_baseline_config("/nonexistent/baselines.yaml"), Error);
  }
}

TEST_CASE("baseline descriptions name every parameter that was set", "[baselines][config]") {
  BaselineConfig c;
  CHECK(describe_normal_baseline("pca", c.normals) == "PCA (k=100)");
  CHECK(describe_position_baseline("pca+lu2018", c.filters) == "PCA (k=100) + Lu 2018 (k=20, 10 it., 1 round)");
  c.filters.pca_update.rounds = 3;
  c.filters.pca_update.update.sheet_scale = 0;
  CHECK(describe_position_baseline("pca+update", c.filters) ==
        "PCA (k=100) + update (k=20, 10 it., σ_n=0.35, no sheet weight, 3 rounds)");
  REQUIRE_THROWS_WITH(describe_position_baseline("rimls", c.filters), Contains("unknown position filter 'rimls'"));
  REQUIRE_THROWS_WITH(describe_normal_baseline("hough", c.normals), Contains("unknown normal estimator 'hough'"));
}
