#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "comparison/compare_methods.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/error.h"
#include "data/dataset_config.h"
#include "comparison/comparison_tables.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("the baselines, the oracle and the floor side by side on a small real cloud", "[evaluation]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 3000);
  const auto entries = read_manifest(manifest);
  const ManifestEntry& entry = find_manifest_entry(entries, "dragknob", 0.01, manifest);
  const ResultScorer scorer(entry, dir.file("ds"), std::filesystem::path(test::real_mesh_path("dragknob")).parent_path().string());
  ComparisonParams params;
  params.dfnf = false;
  params.inference.iterations = 2;
  params.baselines.filters.pca_update.rounds = 2;
  params.baselines.filters.wlop.iterations = 5;
  const CloudComparison c = compare_methods(scorer, scorer.noisy(), nullptr, params);

  for (const std::string& m : params.normal_methods) {
    INFO(m);
    const MethodScore* s = c.find(m, "normals");
    REQUIRE(s);
    CHECK(s->report.has_normals);
    CHECK(s->report.surface.msae > 0);
    CHECK(s->report.surface.msae < 0.5);
    CHECK(s->report.rmse_e3 == Approx(c.input.rmse_e3));  // single shot: positions untouched
  }
  for (const std::string& m : params.filter_methods) {
    INFO(m);
    const MethodScore* s = c.find(m, "filter");
    REQUIRE(s);
    CHECK(s->report.rmse_e3 < c.input.rmse_e3);
    CHECK_FALSE(s->configuration.empty());
  }
  CHECK(c.find("pca+lu2018", "filter")->configuration == "PCA (k=100) + Lu 2018 (k=20, 10 it., 1 round)");
  CHECK(c.find("pca+lu2018", "filter")->iterations.size() == 1);
  CHECK(c.find("pca", "normals")->configuration == "PCA (k=100)");
  const MethodScore* oracle = c.find("oracle", "filter");
  const MethodScore* floor = c.find("floor", "filter");
  const MethodScore* pca = c.find("pca+update", "filter");
  REQUIRE(oracle);
  REQUIRE(floor);
  REQUIRE(pca);
  CHECK(oracle->report.rmse_e3 < pca->report.rmse_e3);
  CHECK(floor->report.rmse_e3 < 0.1 * c.input.rmse_e3);  // the update's drift on clean input
  REQUIRE(pca->iterations.size() == 2);
  CHECK(pca->iterations[0].msae == Approx(c.find("pca", "normals")->report.surface.msae));
  CHECK_FALSE(c.find("dfnf", "normals"));
  // The exact surface's normals beat every estimator at the noisy positions; without dfnf there
  // are no filtered points of its own to score them at.
  const MethodScore* exact = c.find("exact-surface", "normals");
  REQUIRE(exact);
  for (const std::string& m : params.normal_methods) CHECK(exact->report.surface.msae < c.find(m, "normals")->report.surface.msae);
  CHECK_FALSE(c.find("exact-surface", "filter"));

  const std::vector<CloudComparison> rows{c};
  const RowLabel label = [](const CloudComparison& r) { return r.mesh; };
  const std::string normals = normals_table(rows, label, "normals");
  CHECK_THAT(normals, Contains("| dragknob |"));
  CHECK_THAT(normals, Contains("| PCA (k=100) | jet (k=100, degree 2) | VCM (R=5 r_avg, r=3 r_avg) | BF ("));
  CHECK_THAT(normals, Contains("–"));  // dfnf did not run
  CHECK_THAT(normals, Contains("| exact surface | exact / best |"));
  const std::string rmse = filter_table(rows, label, PositionMetric::rmse);
  CHECK_THAT(rmse, Contains("oracle headroom"));
  CHECK_THAT(rmse, Contains("| PCA (k=100) + Lu 2018 (k=20, 10 it., 1 round) |"));
  CHECK_THAT(iteration_table(rows), Contains("| 2 |"));
  const nlohmann::json json = nlohmann::json::parse(comparison_json(c));
  CHECK(json["mesh"] == "dragknob");
  CHECK(json["input"]["method"] == "input");
  REQUIRE(json["methods"].size() == c.methods.size());
  bool pca_listed = false;
  for (const nlohmann::json& method : json["methods"])
    pca_listed = pca_listed || (method["configuration"] == "PCA (k=100)" && method["protocol"] == "normals");
  CHECK(pca_listed);

  Points wrong = scorer.noisy();
  wrong.pop_back();
  REQUIRE_THROWS_WITH(compare_methods(scorer, wrong, nullptr, params), Contains("2999 points"));
  params.dfnf = true;
  REQUIRE_THROWS_WITH(compare_methods(scorer, scorer.noisy(), nullptr, params), Contains("model set"));
}
