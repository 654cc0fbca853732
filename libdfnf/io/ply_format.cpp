#include "io/ply_format.h"

#include <algorithm>

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "io/scalar_bytes.h"
#include "io/text_reader.h"
#include "io/triangulate_polygon.h"

namespace dfnf {

namespace {

bool parse_type(std::string_view name, ScalarType& type) {
  static const struct {
    const char* name;
    ScalarType type;
  } kTypes[] = {{"char", ScalarType::Int8},     {"int8", ScalarType::Int8},      {"uchar", ScalarType::UInt8},
                {"uint8", ScalarType::UInt8},   {"short", ScalarType::Int16},    {"int16", ScalarType::Int16},
                {"ushort", ScalarType::UInt16}, {"uint16", ScalarType::UInt16},  {"int", ScalarType::Int32},
                {"int32", ScalarType::Int32},   {"uint", ScalarType::UInt32},    {"uint32", ScalarType::UInt32},
                {"float", ScalarType::Float32}, {"float32", ScalarType::Float32}, {"double", ScalarType::Float64},
                {"float64", ScalarType::Float64}};
  for (const auto& t : kTypes)
    if (name == t.name) {
      type = t.type;
      return true;
    }
  return false;
}

struct PropertySpec {
  std::string name;
  ScalarType type = ScalarType::Float32;
  bool is_list = false;
  ScalarType count_type = ScalarType::UInt8;
};

struct ElementSpec {
  std::string name;
  size_t count = 0;
  std::vector<PropertySpec> properties;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

// Reads the body of one element in binary.
void read_binary_element(std::istream& in, const std::string& file, const ElementSpec& spec, bool swap,
                         PlyElementData& data) {
  std::vector<int> slot(spec.properties.size());
  for (size_t p = 0; p < spec.properties.size(); ++p)
    slot[p] = spec.properties[p].is_list ? data.list_index(spec.properties[p].name)
                                         : data.scalar_index(spec.properties[p].name);
  char buf[8];
  auto fail_truncated = [&](size_t record) {
    throw Error(fmt::format("{}: truncated binary PLY: element '{}' ends at record {} of {}", file, spec.name,
                            record, spec.count));
  };
  for (size_t r = 0; r < spec.count; ++r) {
    for (size_t p = 0; p < spec.properties.size(); ++p) {
      const PropertySpec& prop = spec.properties[p];
      if (!prop.is_list) {
        if (!in.read(buf, scalar_size(prop.type))) fail_truncated(r);
        data.scalar_values[slot[p]][r] = decode_scalar(buf, prop.type, swap);
        continue;
      }
      if (!in.read(buf, scalar_size(prop.count_type))) fail_truncated(r);
      const double count = decode_scalar(buf, prop.count_type, swap);
      if (!(count >= 0 && count <= 1e6))  // also NaN
        throw Error(fmt::format("{}: element '{}' record {}: list length {} is invalid", file, spec.name, r, count));
      auto& values = data.list_values[slot[p]];
      for (long k = 0; k < static_cast<long>(count); ++k) {
        if (!in.read(buf, scalar_size(prop.type))) fail_truncated(r);
        const double value = decode_scalar(buf, prop.type, swap);
        if (!(std::abs(value) < 9e15))  // also NaN: an index must be an exact integer
          throw Error(fmt::format("{}: element '{}' record {}: list value {} is not an index", file, spec.name, r, value));
        values.push_back(static_cast<long>(value));
      }
      data.list_offsets[slot[p]].push_back(values.size());
    }
  }
}

// ASCII bodies: one record per line, as every writer we know produces.
void read_ascii_element(TextReader& text, const ElementSpec& spec, PlyElementData& data) {
  for (size_t r = 0; r < spec.count; ++r) {
    if (!text.next_line(false))
      throw Error(fmt::format("{}: PLY ends early: element '{}' has {} of {} records", text.file(), spec.name, r,
                              spec.count));
    size_t t = 0;
    for (const PropertySpec& prop : spec.properties) {
      if (!prop.is_list) {
        const double value = text.number(t++, prop.name.c_str(), false);
        // A float property holds a float: "0.9" is the float nearest 0.9, as in a binary file.
        data.scalar_values[data.scalar_index(prop.name)][r] =
            prop.type == ScalarType::Float32 ? static_cast<double>(static_cast<float>(value)) : value;
        continue;
      }
      const long count = text.integer(t++, "list length");
      if (count < 0) text.fail("negative list length");
      const int slot = data.list_index(prop.name);
      for (long k = 0; k < count; ++k) data.list_values[slot].push_back(text.integer(t++, prop.name.c_str()));
      data.list_offsets[slot].push_back(data.list_values[slot].size());
    }
    if (t != text.tokens().size())
      text.fail(fmt::format("element '{}' record has {} values, the header declares {}", spec.name, text.tokens().size(), t));
  }
}

}  // namespace

int PlyElementData::scalar_index(const std::string& n) const {
  for (size_t i = 0; i < scalar_names.size(); ++i)
    if (scalar_names[i] == n) return static_cast<int>(i);
  return -1;
}

int PlyElementData::list_index(const std::string& n) const {
  for (size_t i = 0; i < list_names.size(); ++i)
    if (list_names[i] == n) return static_cast<int>(i);
  return -1;
}

const PlyElementData* PlyData::find(const std::string& n) const {
  for (const auto& e : elements)
    if (e.name == n) return &e;
  return nullptr;
}

PlyData read_ply(std::istream& in, const std::string& file) {
  TextReader header(in, file);
  if (!header.next_line(false) || header.tokens()[0] != "ply")
    throw Error(file + ":1: not a PLY file (the first line must be 'ply')");
  Format format = Format::Ascii;
  bool have_format = false;
  std::vector<ElementSpec> specs;
  for (;;) {
    if (!header.next_line(false)) header.fail("PLY header has no 'end_header'");
    const auto& t = header.tokens();
    if (t[0] == "end_header") break;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) header.fail("'format' needs a value");
      if (t[1] == "ascii") format = Format::Ascii;
      else if (t[1] == "binary_little_endian") format = Format::BinaryLittle;
      else if (t[1] == "binary_big_endian") format = Format::BinaryBig;
      else header.fail("unknown PLY format '" + std::string(t[1]) + "'");
      have_format = true;
    } else if (t[0] == "element") {
      long count = 0;
      if (t.size() != 3 || !parse_integer(t[2], count) || count < 0) header.fail("expected 'element NAME COUNT'");
      specs.push_back({std::string(t[1]), static_cast<size_t>(count), {}});
    } else if (t[0] == "property") {
      if (specs.empty()) header.fail("'property' before any 'element'");
      PropertySpec prop;
      if (t.size() == 5 && t[1] == "list") {
        prop.is_list = true;
        if (!parse_type(t[2], prop.count_type) || !parse_type(t[3], prop.type)) header.fail("unknown list property type");
        prop.name = std::string(t[4]);
      } else if (t.size() == 3) {
        if (!parse_type(t[1], prop.type)) header.fail("unknown property type '" + std::string(t[1]) + "'");
        prop.name = std::string(t[2]);
      } else {
        header.fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      specs.back().properties.push_back(prop);
    } else {
      header.fail("unknown PLY header keyword '" + std::string(t[0]) + "'");
    }
  }
  if (!have_format) throw Error(file + ": PLY header has no 'format' line");

  // Header counts are not trusted for allocation: each element must fit in what follows.
  std::streamoff remaining = -1;
  if (in.eof()) in.clear();  // a header that ends the file without a newline: nothing follows
  if (const std::streampos here = in.tellg(); here != std::streampos(-1)) {
    in.seekg(0, std::ios::end);
    remaining = in.tellg() - here;
    in.seekg(here);
  }
  PlyData ply;
  for (const ElementSpec& spec : specs) {
    if (spec.count > 0 && spec.properties.empty())
      throw Error(fmt::format("{}: PLY element '{}' has {} records but no properties", file, spec.name, spec.count));
    size_t least = 0;  // bytes a record needs at the least
    for (const PropertySpec& prop : spec.properties)
      least += format == Format::Ascii ? 2 : scalar_size(prop.is_list ? prop.count_type : prop.type);
    // A truncated file is reported by the record it ends at; a count far beyond the file's size
    // is reported here, before anything is allocated for it.
    // A stream whose size is unknown still cannot hold more records than memory could.
    constexpr size_t kMostRecords = size_t{1} << 32;
    if ((remaining >= 0 && spec.count > 2 * (static_cast<size_t>(remaining) / std::max<size_t>(least, 1)) + 1024) ||
        spec.count > kMostRecords)
      throw Error(fmt::format("{}: PLY header declares {} '{}' records, but only {} bytes follow", file, spec.count,
                              spec.name, remaining));
    PlyElementData data;
    data.name = spec.name;
    data.count = spec.count;
    for (const PropertySpec& prop : spec.properties) {
      if (prop.is_list) {
        data.list_names.push_back(prop.name);
        data.list_offsets.emplace_back(1, 0);
        data.list_values.emplace_back();
      } else {
        data.scalar_names.push_back(prop.name);
        data.scalar_types.push_back(prop.type);
        data.scalar_values.emplace_back(spec.count);
      }
    }
    if (format == Format::Ascii)
      read_ascii_element(header, spec, data);
    else
      read_binary_element(in, file, spec, format == Format::BinaryBig, data);
    ply.elements.push_back(std::move(data));
  }
  // Rows beyond the declared counts would be dropped without a word: a header that lies.
  if (format == Format::Ascii) {
    if (header.next_line(false))
      header.fail(fmt::format("data beyond the {} records the header declares (fix the 'element' count)",
                              specs.empty() ? 0 : specs.back().count));
  } else if (in.peek() != std::istream::traits_type::eof()) {
    const std::streampos here = in.tellg();
    in.seekg(0, std::ios::end);
    throw Error(fmt::format("{}: {} bytes follow the last record the header declares (fix the 'element' counts)",
                            file, static_cast<long long>(in.tellg() - here)));
  }
  return ply;
}

PointCloud ply_to_point_cloud(const PlyData& ply, const std::string& file) {
  const PlyElementData* vertex = ply.find("vertex");
  if (!vertex) throw Error(file + ": PLY has no 'vertex' element");
  const int ix = vertex->scalar_index("x"), iy = vertex->scalar_index("y"), iz = vertex->scalar_index("z");
  if (ix < 0 || iy < 0 || iz < 0) throw Error(file + ": PLY vertex element lacks x, y or z");
  const int inx = vertex->scalar_index("nx"), iny = vertex->scalar_index("ny"), inz = vertex->scalar_index("nz");
  const bool normals = inx >= 0 && iny >= 0 && inz >= 0;
  PointCloud cloud;
  cloud.points.resize(vertex->count);
  if (normals) cloud.normals.resize(vertex->count);
  for (size_t i = 0; i < vertex->count; ++i) {
    cloud.points[i] = {vertex->scalar_values[ix][i], vertex->scalar_values[iy][i], vertex->scalar_values[iz][i]};
    if (!cloud.points[i].allFinite())
      throw Error(fmt::format("{}: vertex {} has a non-finite coordinate ({}, {}, {})", file, i, cloud.points[i].x(),
                              cloud.points[i].y(), cloud.points[i].z()));
    if (normals)
      cloud.normals[i] = {vertex->scalar_values[inx][i], vertex->scalar_values[iny][i], vertex->scalar_values[inz][i]};
  }
  for (size_t s = 0; s < vertex->scalar_names.size(); ++s) {
    const int si = static_cast<int>(s);
    if (si == ix || si == iy || si == iz || (normals && (si == inx || si == iny || si == inz))) continue;
    cloud.scalars.push_back({vertex->scalar_names[s], vertex->scalar_values[s], vertex->scalar_types[s]});
  }
  return cloud;
}

TriangleMesh ply_to_mesh(const PlyData& ply, const std::string& file) {
  TriangleMesh mesh;
  mesh.vertices = ply_to_point_cloud(ply, file).points;
  const PlyElementData* face = ply.find("face");
  if (!face) throw Error(file + ": PLY has no 'face' element; read it as a point cloud instead");
  int list = face->list_index("vertex_indices");
  if (list < 0) list = face->list_index("vertex_index");
  if (list < 0) throw Error(file + ": PLY face element has no 'vertex_indices' list");
  const auto& offsets = face->list_offsets[list];
  const auto& values = face->list_values[list];
  const long nv = static_cast<long>(mesh.vertices.size());
  for (size_t f = 0; f + 1 < offsets.size(); ++f) {
    const size_t begin = offsets[f], end = offsets[f + 1];
    if (end - begin < 3) throw Error(fmt::format("{}: face {} has {} vertices; a face needs 3", file, f, end - begin));
    for (size_t k = begin; k < end; ++k)
      if (values[k] < 0 || values[k] >= nv)
        throw Error(fmt::format("{}: face {} uses vertex index {}, but there are {} vertices", file, f, values[k], nv));
    const std::vector<long> polygon(values.begin() + static_cast<long>(begin), values.begin() + static_cast<long>(end));
    for (const auto& t : triangulate_polygon(polygon, mesh.vertices)) mesh.faces.push_back({t[0], t[1], t[2]});
  }
  return mesh;
}

namespace {

// {} is the shortest representation that parses back to the same value: exact round trips.
void format_scalar(fmt::memory_buffer& line, double value, ScalarType type) {
  const auto out = std::back_inserter(line);
  if (type == ScalarType::Float32) fmt::format_to(out, " {}", static_cast<float>(value));
  else if (type == ScalarType::Float64) fmt::format_to(out, " {}", value);
  else fmt::format_to(out, " {}", static_cast<long long>(integer_value(value, type)));
}

void write_vertex_header(std::ostream& out, size_t n, bool normals, const std::vector<ScalarField>& scalars,
                         const PlyWriteOptions& options) {
  const char* coordinate = options.float_coordinates ? "float" : "double";
  out << "ply\nformat " << (options.binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment written by dfnf\n";
  out << "element vertex " << n << "\n";
  for (const char* axis : {"x", "y", "z"}) out << "property " << coordinate << " " << axis << "\n";
  if (normals)
    for (const char* axis : {"nx", "ny", "nz"}) out << "property " << coordinate << " " << axis << "\n";
  for (const auto& field : scalars) out << "property " << scalar_type_name(field.type) << " " << field.name << "\n";
}

}  // namespace

namespace {

void check_fields(const PointCloud& cloud) {
  const size_t n = cloud.size();
  if (cloud.has_normals() && cloud.normals.size() != n)
    throw Error(fmt::format("cannot write PLY: {} normals for {} points", cloud.normals.size(), n));
  for (const auto& field : cloud.scalars)
    if (field.values.size() != n)
      throw Error(fmt::format("cannot write PLY: scalar '{}' has {} values for {} points", field.name, field.values.size(), n));
}

}  // namespace

void write_ply_point_cloud_header(std::ostream& out, size_t total, const PointCloud& layout, const PlyWriteOptions& options) {
  write_vertex_header(out, total, layout.has_normals(), layout.scalars, options);
  out << "end_header\n";
}

void write_ply_point_cloud_rows(std::ostream& out, const PointCloud& cloud, const PlyWriteOptions& options) {
  check_fields(cloud);
  const size_t n = cloud.size();
  const ScalarType coordinate = options.float_coordinates ? ScalarType::Float32 : ScalarType::Float64;
  if (options.binary) {
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) put_scalar(out, cloud.points[i][k], coordinate);
      if (cloud.has_normals())
        for (int k = 0; k < 3; ++k) put_scalar(out, cloud.normals[i][k], coordinate);
      for (const auto& field : cloud.scalars) put_scalar(out, field.values[i], field.type);
    }
    return;
  }
  fmt::memory_buffer line;
  for (size_t i = 0; i < n; ++i) {
    line.clear();
    for (int k = 0; k < 3; ++k) format_scalar(line, cloud.points[i][k], coordinate);
    if (cloud.has_normals())
      for (int k = 0; k < 3; ++k) format_scalar(line, cloud.normals[i][k], coordinate);
    for (const auto& field : cloud.scalars) format_scalar(line, field.values[i], field.type);
    line.push_back('\n');
    out.write(line.data() + 1, static_cast<std::streamsize>(line.size() - 1));  // without the leading space
  }
}

void write_ply_point_cloud(std::ostream& out, const PointCloud& cloud, const PlyWriteOptions& options) {
  check_fields(cloud);
  write_ply_point_cloud_header(out, cloud.size(), cloud, options);
  write_ply_point_cloud_rows(out, cloud, options);
}

void write_ply_mesh(std::ostream& out, const TriangleMesh& mesh, const PlyWriteOptions& options) {
  write_vertex_header(out, mesh.vertices.size(), false, {}, options);
  out << "element face " << mesh.faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  const ScalarType coordinate = options.float_coordinates ? ScalarType::Float32 : ScalarType::Float64;
  if (options.binary) {
    for (const Vec3& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) put_scalar(out, v[k], coordinate);
    for (const auto& f : mesh.faces) {
      put_scalar(out, 3, ScalarType::UInt8);
      for (int k = 0; k < 3; ++k) put_scalar(out, f[k], ScalarType::Int32);
    }
    return;
  }
  for (const Vec3& v : mesh.vertices) out << fmt::format("{} {} {}\n", v.x(), v.y(), v.z());
  for (const auto& f : mesh.faces) out << fmt::format("3 {} {} {}\n", f[0], f[1], f[2]);
}

}  // namespace dfnf
