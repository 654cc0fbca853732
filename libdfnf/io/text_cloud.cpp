#include "io/text_cloud.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "io/text_reader.h"

namespace dfnf {

namespace {

enum class Role { X, Y, Z, NX, NY, NZ, Field, Skip };

struct Column {
  Role role = Role::Skip;
  std::string name;     ///< the field's name (Role::Field)
  bool colour = false;  ///< red, green or blue
};

bool is_identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// One column's meaning from its name; `where` prefixes errors.
Column column_named(std::string_view raw, const std::string& where) {
  std::string name(raw);
  if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') && name.back() == name.front())
    name = name.substr(1, name.size() - 2);
  if (name.rfind("//", 0) == 0) name = name.substr(2);  // CloudCompare writes "//X,Y,Z"
  std::string key = name;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
  static const struct {
    const char* key;
    Role role;
    const char* field;
  } kNames[] = {{"x", Role::X, ""},           {"y", Role::Y, ""},          {"z", Role::Z, ""},
                {"nx", Role::NX, ""},         {"ny", Role::NY, ""},        {"nz", Role::NZ, ""},
                {"normal_x", Role::NX, ""},   {"normal_y", Role::NY, ""},  {"normal_z", Role::NZ, ""},
                {"r", Role::Field, "red"},    {"g", Role::Field, "green"}, {"b", Role::Field, "blue"},
                {"red", Role::Field, "red"},  {"green", Role::Field, "green"}, {"blue", Role::Field, "blue"},
                {"i", Role::Field, "intensity"}, {"intensity", Role::Field, "intensity"}, {"_", Role::Skip, ""}};
  for (const auto& n : kNames)
    if (key == n.key) {
      Column c{n.role, n.field, false};
      c.colour = c.name == "red" || c.name == "green" || c.name == "blue";
      return c;
    }
  if (!is_identifier(name))
    throw Error(fmt::format("{}: column name '{}' is not a name (letters, digits and _, not starting with a digit)",
                            where, std::string(raw)));
  return {Role::Field, name, false};
}

// x, y, z once each; normals all or none; no field twice.
void check_columns(const std::vector<Column>& columns, const std::string& where) {
  int count[6] = {0, 0, 0, 0, 0, 0};
  std::vector<std::string> names;
  for (const Column& c : columns) {
    if (c.role == Role::Field) {
      if (std::find(names.begin(), names.end(), c.name) != names.end())
        throw Error(fmt::format("{}: column '{}' is named twice", where, c.name));
      names.push_back(c.name);
    } else if (c.role != Role::Skip) {
      ++count[static_cast<int>(c.role)];
    }
  }
  static const char* const kAxes[6] = {"x", "y", "z", "nx", "ny", "nz"};
  for (int k = 0; k < 6; ++k)
    if (count[k] > 1) throw Error(fmt::format("{}: column '{}' is named twice", where, kAxes[k]));
  for (int k = 0; k < 3; ++k)
    if (count[k] == 0) throw Error(fmt::format("{}: no column is '{}'; x, y and z are required", where, kAxes[k]));
  if (count[3] + count[4] + count[5] != 0 && count[3] + count[4] + count[5] != 3)
    throw Error(where + ": name all three normal columns (nx, ny, nz) or none");
}

std::vector<Column> parse_column_map(const std::string& map, const std::string& where) {
  std::vector<Column> columns;
  size_t begin = 0;
  for (;;) {
    const size_t end = std::min(map.find(',', begin), map.size());
    std::string name = map.substr(begin, end - begin);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name.empty()) throw Error(fmt::format("{}: an empty name at column {} of '{}'", where, columns.size() + 1, map));
    columns.push_back(column_named(name, where));
    if (end == map.size()) break;
    begin = end + 1;
  }
  check_columns(columns, where);
  return columns;
}

std::vector<Column> columns_of(std::initializer_list<const char*> names) {
  std::vector<Column> columns;
  for (const char* n : names) columns.push_back(column_named(n, ""));
  return columns;
}

// The format's convention for a file of `n` columns; empty when there is none.
std::vector<Column> conventional_columns(TextCloudFormat format, size_t n) {
  if (n == 3) return columns_of({"x", "y", "z"});
  if (format == TextCloudFormat::Pts) {
    if (n == 4) return columns_of({"x", "y", "z", "intensity"});
    if (n == 6) return columns_of({"x", "y", "z", "red", "green", "blue"});
    if (n == 7) return columns_of({"x", "y", "z", "intensity", "red", "green", "blue"});
    return {};
  }
  if (n == 6) return columns_of({"x", "y", "z", "nx", "ny", "nz"});
  return {};
}

bool all_numbers(const std::vector<std::string_view>& tokens) {
  double v = 0;
  return std::all_of(tokens.begin(), tokens.end(), [&](std::string_view t) { return parse_double(t, v); });
}

ScalarType field_type(const std::vector<double>& values, bool colour) {
  if (colour && std::all_of(values.begin(), values.end(),
                            [](double v) { return v >= 0 && v <= 255 && v == std::floor(v); }))
    return ScalarType::UInt8;
  const bool exact_in_float = std::all_of(values.begin(), values.end(), [](double v) {
    return std::isnan(v) || static_cast<double>(static_cast<float>(v)) == v;
  });
  return exact_in_float ? ScalarType::Float32 : ScalarType::Float64;
}

}  // namespace

void check_column_map(const std::string& columns) {
  if (!columns.empty()) parse_column_map(columns, "--columns");
}

PointCloud read_text_cloud(std::istream& in, const std::string& file, TextCloudFormat format, const std::string& map) {
  TextReader text(in, file);
  if (format == TextCloudFormat::Csv) text.set_separators(",;");
  std::vector<Column> columns = map.empty() ? std::vector<Column>{} : parse_column_map(map, file + ": --columns");
  const bool given = !columns.empty();
  bool unit_normals_required = false;  // normals by convention, not by name: they must be unit vectors
  size_t width = 0;
  long first_row_line = 0;
  long block_left = -1, block_line = 0;  // PTS: points still due after the count line at block_line
  std::vector<std::vector<double>> values;  // [column][row]
  size_t rows = 0;
  while (text.next_line()) {
    const auto& t = text.tokens();
    if (format == TextCloudFormat::Csv && rows == 0 && width == 0 && !all_numbers(t)) {
      if (!given) {  // a header line names the columns
        for (const auto& name : t) columns.push_back(column_named(name, fmt::format("{}:{}", file, text.line_number())));
        check_columns(columns, fmt::format("{}:{}", file, text.line_number()));
      }
      width = t.size();
      if (given && columns.size() != width)
        text.fail(fmt::format("--columns names {} columns, the header line {}", columns.size(), width));
      values.assign(width, {});
      continue;
    }
    if (format == TextCloudFormat::Pts && t.size() == 1) {
      long count = 0;
      if (!parse_integer(t[0], count) || count < 0) text.fail("a PTS count line holds one whole number of points");
      if (block_left > 0)
        text.fail(fmt::format("the count line at line {} announced {} more points than came before this one",
                              block_line, block_left));
      block_left = count;
      block_line = text.line_number();
      continue;
    }
    if (width == 0) {
      width = t.size();
      first_row_line = text.line_number();
      if (given && columns.size() != width)
        text.fail(fmt::format("--columns names {} columns, the file has {}", columns.size(), width));
      if (!given) {
        columns = conventional_columns(format, width);
        if (columns.empty())
          text.fail(fmt::format("{} columns: say what they hold with --columns (for example --columns x,y,z,r,g,b)",
                                width));
        unit_normals_required = columns.size() == 6 && columns[3].role == Role::NX;
      }
      values.assign(width, {});
    } else if (t.size() != width) {
      text.fail(fmt::format("expected {} columns like line {}, found {}", width,
                            first_row_line ? first_row_line : text.line_number() - 1, t.size()));
    } else if (first_row_line == 0) {
      first_row_line = text.line_number();
    }
    if (block_left == 0)
      text.fail(fmt::format("more points than the count line at line {} announced", block_line));
    if (block_left > 0) --block_left;
    for (size_t c = 0; c < width; ++c) {
      const Column& column = columns[c];
      if (column.role == Role::Skip) {
        values[c].push_back(0);
        continue;
      }
      const std::string what = column.role == Role::Field ? column.name : std::string("coordinate");
      values[c].push_back(text.number(c, what.c_str(), column.role != Role::Field));
    }
    if (unit_normals_required) {
      const double length = std::sqrt(values[3].back() * values[3].back() + values[4].back() * values[4].back() +
                                      values[5].back() * values[5].back());
      if (std::abs(length - 1) > 1e-3)
        text.fail(fmt::format("columns 4-6 are not a unit normal (length {:.4g}); if they hold something else, such "
                              "as colours, say so with --columns (for example --columns x,y,z,r,g,b)",
                              length));
    }
    ++rows;
  }
  if (block_left > 0)
    throw Error(fmt::format("{}: the count line at line {} announced {} more points than the file holds", file,
                            block_line, block_left));
  PointCloud cloud;
  cloud.points.resize(rows);
  const bool normals = std::any_of(columns.begin(), columns.end(), [](const Column& c) { return c.role == Role::NX; });
  if (normals) cloud.normals.resize(rows);
  for (size_t c = 0; c < columns.size() && rows > 0; ++c) {
    const Role role = columns[c].role;
    if (role == Role::Skip) continue;
    if (role == Role::Field) {
      const ScalarType type = field_type(values[c], columns[c].colour);
      cloud.scalars.push_back({columns[c].name, std::move(values[c]), type});
      continue;
    }
    const int k = static_cast<int>(role);
    for (size_t r = 0; r < rows; ++r) (k < 3 ? cloud.points[r][k] : cloud.normals[r][k - 3]) = values[c][r];
  }
  return cloud;
}

}  // namespace dfnf
