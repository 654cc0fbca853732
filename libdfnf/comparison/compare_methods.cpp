#include "comparison/compare_methods.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>

#include "baselines/describe_baseline.h"
#include "core/error.h"
#include "core/rounded.h"
#include "filter/statistical_outliers.h"
#include "metrics/surface_distance.h"

namespace dfnf {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Scores each round of an update-driven filter: the normals at the positions they were
// estimated at, the positions after the round. Its own time is kept apart from the method's.
struct IterationLog {
  IterationLog(const ResultScorer& s, Points start) : scorer(s), before(std::move(start)) {}

  const ResultScorer& scorer;
  Points before;  ///< the cloud the round started from
  std::vector<IterationScore> scores;
  double seconds = 0;

  void record(int iteration, const Normals* normals, const Points& updated) {
    const auto start = Clock::now();
    IterationScore s;
    s.iteration = iteration;
    s.msae = normals ? scorer.score(before, normals).surface.msae : -1.0;
    const EvaluationReport positions = scorer.score(updated);
    s.rmse_e3 = positions.rmse_e3;
    s.chamfer_e5 = positions.chamfer_e5;
    scores.push_back(s);
    before = updated;
    seconds += since(start);
  }
};

}  // namespace

const MethodScore* CloudComparison::find(const std::string& method, const std::string& protocol) const {
  for (const MethodScore& m : methods)
    if (m.method == method && m.protocol == protocol) return &m;
  return nullptr;
}

CloudComparison compare_methods(const ResultScorer& scorer, const Points& input, ModelSet* models,
                                const ComparisonParams& params, const std::function<void(const std::string&)>& on_method,
                                const ResultCallback& on_result) {
  if (input.size() != scorer.noisy().size())
    throw Error(fmt::format("compare: the input has {} points, the ground truth {}", input.size(), scorer.noisy().size()));
  if (params.dfnf && !models) throw Error("compare: dfnf needs a model set");
  CloudComparison out;
  out.mesh = scorer.entry().mesh;
  out.level = scorer.entry().level;
  out.points = input.size();
  out.input = scorer.score(input);

  InferenceParams inference = params.inference;
  inference.threads = params.threads;
  PositionUpdateParams update = inference.update;
  update.threads = params.threads;
  PositionBaselineParams filter_params = params.baselines.filters;
  filter_params.threads = params.threads;
  NormalBaselineParams normal_params = params.baselines.normals;
  normal_params.threads = params.threads;

  auto add = [&](const std::string& method, const std::string& protocol, EvaluationReport report, double seconds,
                 std::vector<IterationScore> iterations, const Points& points, const Normals* normals,
                 const std::vector<uint8_t>* labels = nullptr, const std::string& configuration = {}) {
    out.methods.push_back({method, protocol, configuration, std::move(report), seconds, std::move(iterations)});
    if (on_result) on_result(out.methods.back(), points, normals ? *normals : Normals{}, labels);
  };
  auto announce = [&](const std::string& name) {
    if (on_method) on_method(name);
  };

  for (const std::string& method : params.normal_methods) {
    announce(method);
    const auto start = Clock::now();
    const Normals normals = estimate_baseline_normals(method, input, normal_params);
    const double seconds = since(start);
    add(method, "normals", scorer.score(input, &normals), seconds, {}, input, &normals, nullptr,
        describe_normal_baseline(method, normal_params));
  }
  std::vector<uint8_t> excluded(input.size(), 0);
  if (params.dfnf && params.outlier_step) {
    OutlierParams op;
    op.threads = params.threads;
    excluded = flag_statistical_outliers(input, op);
  }
  if (params.dfnf) {
    announce("dfnf");
    InferenceParams single = inference;
    single.move_points = false;
    const auto start = Clock::now();
    Points cloud = input;
    const PassResult pass = filter_point_cloud_excluding(cloud, excluded, *models, single);
    const double seconds = since(start);
    add("dfnf", "normals", scorer.score(input, &pass.normals, &pass.feature), seconds, {}, input, &pass.normals, &pass.feature);
  }
  // The exact surface's normal at the same positions: a reference, not a method. Against the
  // sample-based surface GT it is not perfect near an edge, and what it scores bounds how far
  // any estimator of the true surface can go below the baselines.
  auto add_exact_surface = [&](const std::string& protocol, const Points& points) {
    announce("exact-surface");
    const auto start = Clock::now();
    const Normals exact = nearest_face_normals(points, scorer.mesh(), params.threads);
    add("exact-surface", protocol, scorer.score(points, &exact), since(start), {}, points, &exact);
  };
  if (params.oracle) add_exact_surface("normals", input);

  for (const std::string& method : params.filter_methods) {
    announce(method);
    const std::string configuration = describe_position_baseline(method, filter_params);  // throws for unknown names
    const auto start = Clock::now();
    IterationLog log(scorer, input);
    const FilteredCloud result = run_position_baseline(method, input, filter_params,
                                                       [&](int iteration, const Points& updated, const Normals& normals) {
                                                         log.record(iteration, &normals, updated);
                                                       });
    const double seconds = since(start) - log.seconds;
    const Normals* normals = result.normals.empty() ? nullptr : &result.normals;
    add(method, "filter", scorer.score(result.points, normals, nullptr, result.keeps_order), seconds, std::move(log.scores),
        result.points, normals, nullptr, configuration);
  }

  if (params.dfnf) {
    announce("dfnf (filter)");
    const auto start = Clock::now();
    Points cloud = input;
    IterationLog log(scorer, input);
    const PassResult last = filter_point_cloud_excluding(cloud, excluded, *models, inference,
                                                         [&](int iteration, const Points& updated, const PassResult& pass) {
                                                           log.record(iteration, &pass.normals, updated);
                                                         });
    const double seconds = since(start) - log.seconds;
    add("dfnf", "filter", scorer.score(cloud, &last.normals), seconds, std::move(log.scores), cloud, &last.normals,
        &last.feature);
    if (params.oracle) add_exact_surface("filter", cloud);  // at dfnf's filtered points
  }

  if (params.oracle) {
    const auto oracle_normals = [&](const Points& current) { return scorer.surface_normals(current); };
    for (const bool from_clean : {false, true}) {
      const std::string name = from_clean ? "floor" : "oracle";
      announce(name);
      const auto start = Clock::now();
      Points cloud = from_clean ? scorer.clean().points : input;
      IterationLog log(scorer, cloud);
      filter_with_normals(cloud, oracle_normals, inference.iterations, update,
                          [&](int iteration, const Points& updated, const Normals&) { log.record(iteration, nullptr, updated); });
      const double seconds = since(start) - log.seconds;
      const Normals truth = scorer.surface_normals(cloud);
      add(name, "filter", scorer.score(cloud), seconds, std::move(log.scores), cloud, &truth);
    }
  }
  return out;
}

std::string comparison_json(const CloudComparison& c) {
  nlohmann::ordered_json json = {{"mesh", c.mesh},
                                 {"level", c.level},
                                 {"points", c.points},
                                 {"outliers", c.outliers},
                                 {"input", nlohmann::ordered_json::parse(report_json(c.input, "input"))},
                                 {"methods", nlohmann::ordered_json::array()}};
  for (const MethodScore& s : c.methods) {
    nlohmann::ordered_json report = nlohmann::ordered_json::parse(report_json(s.report, s.method));
    report["protocol"] = s.protocol;
    report["configuration"] = s.configuration;
    report["seconds"] = rounded(s.seconds, 4);
    nlohmann::ordered_json iterations = nlohmann::ordered_json::array();
    for (const IterationScore& it : s.iterations)
      iterations.push_back({{"iteration", it.iteration},
                            {"msae", rounded(it.msae, 6)},
                            {"rmse_e3", rounded(it.rmse_e3, 6)},
                            {"chamfer_e5", rounded(it.chamfer_e5, 6)}});
    report["iterations"] = std::move(iterations);
    json["methods"].push_back(std::move(report));
  }
  return json.dump();
}

}  // namespace dfnf
