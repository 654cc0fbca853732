#pragma once
/// \file
/// The inference options that dfnf-infer and dfnf-compare share, on CLI11: --config, -k,
/// --threshold and the ablation switches. Header only and beside the binaries, so that the
/// library does not depend on CLI11.
///
///   InferenceOptions options;
///   dfnf::InferenceParams params = options.preload(argc, argv);   // --config, before parsing
///   options.add_to(app, params, "kappa: ...");
///   ... parse ...
///   options.apply(app, params);
#include <CLI/CLI.hpp>

#include <string>

#include "core/command_line.h"
#include "infer/inference_config.h"
#include "infer/point_cloud_filter.h"

namespace dfnf {

struct InferenceOptions {
  std::string config_path;
  bool no_vote = false, no_fallback = false, sharp_normals = false, no_perturb = false;

  /// The parameters of --config FILE (or --config=FILE) when given, else the defaults. Read
  /// before the other options are declared, so that the options given on the command line
  /// override the file (CLI11 writes into the parameters only what was given). Throws
  /// dfnf::Error naming the file, key and line of a bad config.
  InferenceParams preload(int argc, char** argv) {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      if (arg == "--config" && a + 1 < argc) config_path = argv[a + 1];
      else if (arg.rfind("--config=", 0) == 0) config_path = arg.substr(9);
    }
    return config_path.empty() ? InferenceParams() : load_inference_config(config_path);
  }

  /// Declares --config, -k/--iterations (help: `iterations_help`), --threshold, --no-perturb,
  /// --no-vote, --no-fallback and --sharp-normals, writing into `params` and this.
  void add_to(CLI::App& app, InferenceParams& params, const std::string& iterations_help) {
    app.add_option("--config", config_path,
                   "inference parameters (YAML, like configs/infer.yaml); options given here override it");
    app.add_option("-k,--iterations", params.iterations, iterations_help)->capture_default_str()->check(CLI::Range(1, 1000));
    app.add_option("--threshold", params.feature_threshold,
                   "feature score threshold; 0 = the one stored with the classifier (chosen on its validation meshes), "
                   "1 or more = no feature points")
        ->capture_default_str()
        ->check(non_negative());
    app.add_flag("--no-perturb", no_perturb, "without the perturbation of feature points' patch centres");
    app.add_flag("--no-vote", no_vote, "without plane voting (and so without hedged normals)");
    app.add_flag("--no-fallback", no_fallback,
                 "vote at every point, also where its ball holds no second face (default there: the non-feature net's "
                 "normal)");
    app.add_flag("--sharp-normals", sharp_normals, "report the sharp normals that drive the update, not the hedged ones");
  }

  /// After parsing: -k given means exactly that many passes; the switches given turn their
  /// stages off (a switch not given leaves the config's value).
  void apply(const CLI::App& app, InferenceParams& params) const {
    if (app.count("--iterations") > 0) params.adaptive = false;
    if (no_perturb) params.perturb = false;
    if (no_vote) params.vote = false;
    if (no_fallback) params.no_rival_fallback = false;
    if (sharp_normals) params.hedge = false;
  }
};

}  // namespace dfnf
