#pragma once
/// \file
/// dfnf-infer's parameters from YAML. `configs/infer.yaml` mirrors InferenceParams
/// (infer/inference_params.h) section by section and holds exactly its defaults:
///
///     inference:  feature_threshold, iterations, move_points, perturb, batch_size,
///                 adaptive, max_shift, stop_shift, total_shift, full_update_noise, vote, hedge, threads
///     spacing:    k, band                             (geometry/average_spacing.h)
///     voting:     radius, fit_radius, ..., exact_noise (geometry/normal_voting.h)
///     update:     k, iterations, normal_sigma, sheet_scale, min_sheet
///                                                     (filter/position_update.h)
///
/// A missing key keeps its default; an unknown key, a value of the wrong type or one out of
/// range is an error naming the file, the key and the line. Command-line options given
/// alongside a config override it.
#include <string>

#include "infer/inference_params.h"

namespace dfnf {

/// Reads `path`. Throws dfnf::Error as described above.
InferenceParams load_inference_config(const std::string& path);
/// The same from YAML text; `origin` names it in messages.
InferenceParams parse_inference_config(const std::string& yaml, const std::string& origin);

}  // namespace dfnf
