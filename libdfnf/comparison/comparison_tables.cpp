#include "comparison/comparison_tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace dfnf {

namespace {

const std::string kNone = "–";

struct Column {
  std::string title;
  std::function<std::optional<double>(const CloudComparison&)> value;
  int decimals = 4;
};

std::optional<double> mean(const std::vector<CloudComparison>& rows, const Column& column) {
  double sum = 0;
  size_t count = 0;
  for (const CloudComparison& row : rows)
    if (const auto v = column.value(row)) {
      sum += *v;
      ++count;
    }
  if (count != rows.size() || count == 0) return std::nullopt;
  return sum / count;
}

std::string cell(const std::optional<double>& v, int decimals) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : kNone;
}

std::string render(const std::vector<CloudComparison>& rows, const RowLabel& label, const std::string& first,
                   const std::vector<Column>& columns) {
  std::string out = "| " + first + " |";
  std::string rule = "|---|";
  for (const Column& c : columns) {
    out += " " + c.title + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const CloudComparison& row : rows) {
    out += "| " + label(row) + " |";
    for (const Column& c : columns) out += " " + cell(c.value(row), c.decimals) + " |";
    out += "\n";
  }
  if (rows.size() > 1) {
    out += "| **mean** |";
    for (const Column& c : columns) out += " " + cell(mean(rows, c), c.decimals) + " |";
    out += "\n";
  }
  return out;
}

std::optional<double> msae(const CloudComparison& row, const std::string& method, const std::string& protocol) {
  const MethodScore* m = row.find(method, protocol);
  if (!m || !m->report.has_normals) return std::nullopt;
  return m->report.surface.msae;
}

std::optional<double> position(const CloudComparison& row, const std::string& method, PositionMetric metric) {
  const MethodScore* m = row.find(method, "filter");
  if (!m) return std::nullopt;
  return metric == PositionMetric::rmse ? m->report.rmse_e3 : m->report.chamfer_e5;
}

const std::vector<std::pair<std::string, std::string>> kNormalTitles{
    {"pca", "PCA"}, {"jet", "jet"}, {"vcm", "VCM"}, {"bf", "BF"}, {"pca+update", "PCA+update"}, {"bf+update", "BF+update"},
    {"pca+lu2018", "PCA+Lu 2018"}};
const std::vector<std::pair<std::string, std::string>> kFilterTitles{
    {"jet-smooth", "jet smoothing"}, {"bilateral", "bilateral"}, {"wlop", "WLOP"},
    {"pca+update", "PCA+update"},    {"bf+update", "BF+update"}, {"pca+lu2018", "PCA+Lu 2018"},
    {"dfnf", "**dfnf**"},            {"oracle", "oracle"},       {"floor", "floor (clean input)"}};

// The methods of `titles` that ran in at least one row under `protocol`, each titled by its
// configuration (a baseline's parameters) where it has one, so that a table says what it ran.
std::vector<std::pair<std::string, std::string>> present(const std::vector<CloudComparison>& rows,
                                                         const std::vector<std::pair<std::string, std::string>>& titles,
                                                         const std::string& protocol) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [method, title] : titles)
    for (const CloudComparison& r : rows)
      if (const MethodScore* m = r.find(method, protocol)) {
        out.emplace_back(method, m->configuration.empty() ? title : m->configuration);
        break;
      }
  return out;
}

// `method`'s MSAE over the lowest of the `baselines`' in the same row.
std::optional<double> ratio_to_best(const CloudComparison& row, const std::string& method,
                                    const std::vector<std::pair<std::string, std::string>>& baselines,
                                    const std::string& protocol) {
  const auto value = msae(row, method, protocol);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& b : baselines)
    if (const auto v = msae(row, b.first, protocol)) best = std::min(best, *v);
  if (!value || !std::isfinite(best) || best <= 0) return std::nullopt;
  return *value / best;
}

}  // namespace

std::string normals_table(const std::vector<CloudComparison>& rows, const RowLabel& label, const std::string& protocol) {
  const auto others = present(rows, kNormalTitles, protocol);
  std::vector<Column> columns;
  for (const auto& [method, title] : others)
    columns.push_back({title, [m = method, protocol](const CloudComparison& r) { return msae(r, m, protocol); }});
  columns.push_back({"**dfnf**", [protocol](const CloudComparison& r) { return msae(r, "dfnf", protocol); }});
  columns.push_back(
      {"dfnf / best", [others, protocol](const CloudComparison& r) { return ratio_to_best(r, "dfnf", others, protocol); }, 2});
  if (std::any_of(rows.begin(), rows.end(), [&](const CloudComparison& r) { return msae(r, "exact-surface", protocol); })) {
    columns.push_back({protocol == "filter" ? "exact surface at dfnf's points" : "exact surface",
                       [protocol](const CloudComparison& r) { return msae(r, "exact-surface", protocol); }});
    columns.push_back({"exact / best",
                       [others, protocol](const CloudComparison& r) { return ratio_to_best(r, "exact-surface", others, protocol); },
                       2});
  }
  return render(rows, label, "mesh", columns);
}

std::string filter_table(const std::vector<CloudComparison>& rows, const RowLabel& label, PositionMetric metric) {
  std::vector<Column> columns;
  for (const auto& [method, title] : present(rows, kFilterTitles, "filter"))
    columns.push_back({title, [m = method, metric](const CloudComparison& r) { return position(r, m, metric); }, 3});
  if (metric == PositionMetric::rmse) {
    columns.push_back({"oracle headroom", [](const CloudComparison& r) -> std::optional<double> {
                         const auto pca = position(r, "pca+update", PositionMetric::rmse);
                         const auto oracle = position(r, "oracle", PositionMetric::rmse);
                         if (!pca || !oracle || *pca <= 0) return std::nullopt;
                         return (*pca - *oracle) / *pca;
                       }, 2});
    columns.push_back({"gap closed by dfnf", [](const CloudComparison& r) -> std::optional<double> {
                         const auto pca = position(r, "pca+update", PositionMetric::rmse);
                         const auto oracle = position(r, "oracle", PositionMetric::rmse);
                         const auto ours = position(r, "dfnf", PositionMetric::rmse);
                         if (!pca || !oracle || !ours || *pca - *oracle <= 0) return std::nullopt;
                         return (*pca - *ours) / (*pca - *oracle);
                       }, 2});
  }
  return render(rows, label, "mesh", columns);
}

std::string classification_table(const std::vector<CloudComparison>& rows, const RowLabel& label) {
  auto field = [](bool precision) {
    return [precision](const CloudComparison& r) -> std::optional<double> {
      const MethodScore* m = r.find("dfnf", "normals");
      if (!m || !m->report.has_labels) return std::nullopt;
      return precision ? m->report.precision : m->report.recall;
    };
  };
  const std::vector<Column> columns{{"precision (accuracy)", field(true), 3}, {"recall", field(false), 3}};
  return render(rows, label, "mesh", columns);
}

std::string iteration_table(const std::vector<CloudComparison>& rows) {
  std::vector<std::string> methods;
  size_t longest = 0;
  for (const char* name : {"pca+update", "bf+update", "pca+lu2018", "dfnf", "oracle", "floor"})
    for (const CloudComparison& r : rows)
      if (const MethodScore* m = r.find(name, "filter"); m && !m->iterations.empty()) {
        methods.push_back(name);
        longest = std::max(longest, m->iterations.size());
        break;
      }
  std::string out = "| iteration |";
  std::string rule = "|---|";
  for (const auto& m : methods)
    if (m != "oracle" && m != "floor") {
      out += " MSAE " + m + " |";
      rule += "---|";
    }
  for (const auto& m : methods) {
    out += " RMSE " + m + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  auto average = [&](const std::string& method, size_t i, bool rmse) -> std::optional<double> {
    double sum = 0;
    size_t count = 0;
    for (const CloudComparison& r : rows)
      if (const MethodScore* m = r.find(method, "filter"); m && i < m->iterations.size()) {
        sum += rmse ? m->iterations[i].rmse_e3 : m->iterations[i].msae;
        ++count;
      }
    if (count == 0) return std::nullopt;
    return sum / count;
  };
  for (size_t i = 0; i < longest; ++i) {
    out += fmt::format("| {} |", i + 1);
    for (const auto& m : methods)
      if (m != "oracle" && m != "floor") out += " " + cell(average(m, i, false), 4) + " |";
    for (const auto& m : methods) out += " " + cell(average(m, i, true), 3) + " |";
    out += "\n";
  }
  return out;
}

std::string summary_table(const CloudComparison& c) {
  struct Family {
    const char *title, *normals, *filter;
  };
  const Family families[] = {{"PCA (+ update)", "pca", "pca+update"}, {"jet (+ jet smoothing)", "jet", "jet-smooth"},
                             {"bilateral (BF + CGAL bilateral)", "bf", "bilateral"}, {"**dfnf**", "dfnf", "dfnf"},
                             {"oracle update (GT normals)", "", "oracle"}};
  std::string out = fmt::format("{} at {:g} % noise, {} points; MSAE in rad² against the surface GT.\n\n", c.mesh, 100 * c.level,
                                c.points);
  out += "| method | MSAE, normals only | MSAE after filtering | RMSE ×1e-3 | Chamfer ×1e-5 | seconds |\n|---|---|---|---|---|---|\n";
  out += fmt::format("| noisy input | – | – | {:.3f} | {:.3f} | – |\n", c.input.rmse_e3, c.input.chamfer_e5);
  for (const Family& f : families) {
    const MethodScore* single = *f.normals ? c.find(f.normals, "normals") : nullptr;
    const MethodScore* filtered = c.find(f.filter, "filter");
    if (!single && !filtered) continue;
    auto normals = [](const MethodScore* m) {
      return m && m->report.has_normals ? fmt::format("{:.4f}", m->report.surface.msae) : kNone;
    };
    const double seconds = (single ? single->seconds : 0) + (filtered ? filtered->seconds : 0);
    out += fmt::format("| {} | {} | {} | {} | {} | {:.1f} |\n", f.title, normals(single), normals(filtered),
                       filtered ? fmt::format("{:.3f}", filtered->report.rmse_e3) : kNone,
                       filtered ? fmt::format("{:.3f}", filtered->report.chamfer_e5) : kNone, seconds);
  }
  return out;
}

std::string timing_table(const std::vector<CloudComparison>& rows) {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const CloudComparison& r : rows)
    for (const MethodScore& m : r.methods)
      if (std::find(keys.begin(), keys.end(), std::make_pair(m.method, m.protocol)) == keys.end())
        keys.emplace_back(m.method, m.protocol);
  std::string out = "| method | protocol | mean seconds |\n|---|---|---|\n";
  for (const auto& [method, protocol] : keys) {
    double sum = 0;
    size_t count = 0;
    for (const CloudComparison& r : rows)
      if (const MethodScore* m = r.find(method, protocol)) {
        sum += m->seconds;
        ++count;
      }
    out += fmt::format("| {} | {} | {:.2f} |\n", method, protocol, sum / count);
  }
  return out;
}

}  // namespace dfnf
