#pragma once
/// \file
/// Markdown tables from method comparisons (comparison/compare_methods.h): the paper's Table 1
/// and Table 2 analogues, classification accuracy, per-iteration errors and timings. One row
/// per compared cloud, labelled by `label` (the mesh, a point count, an outlier share), and a
/// mean row. A method that did not run shows "–".
#include <functional>
#include <string>
#include <vector>

#include "comparison/compare_methods.h"

namespace dfnf {

using RowLabel = std::function<std::string(const CloudComparison&)>;

/// MSAE (surface GT, rad²) of the "normals" protocol, or of the "filter" protocol's final
/// normals; the last column is dfnf / the best other method.
std::string normals_table(const std::vector<CloudComparison>& rows, const RowLabel& label, const std::string& protocol);

/// RMSE (×1e-3) or Chamfer (×1e-5) of every filter, with the oracle, the update's floor, the
/// oracle's headroom over PCA+update and the share of it dfnf closes.
enum class PositionMetric { rmse, chamfer };
std::string filter_table(const std::vector<CloudComparison>& rows, const RowLabel& label, PositionMetric metric);

/// dfnf's classifier on the noisy input: precision (the paper's accuracy) and recall.
std::string classification_table(const std::vector<CloudComparison>& rows, const RowLabel& label);

/// Per iteration 1..κ, the mean over `rows` of MSAE and RMSE for each update-driven method.
std::string iteration_table(const std::vector<CloudComparison>& rows);

/// One cloud, one row per method family: single-shot MSAE, MSAE after filtering, RMSE,
/// Chamfer and seconds (PCA with PCA+update, jet with jet smoothing, BF with CGAL's bilateral
/// filter, dfnf, and the oracle when present).
std::string summary_table(const CloudComparison& comparison);

/// Mean seconds per method and protocol.
std::string timing_table(const std::vector<CloudComparison>& rows);

}  // namespace dfnf
