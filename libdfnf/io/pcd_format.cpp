#include "io/pcd_format.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "io/scalar_bytes.h"
#include "io/text_reader.h"

namespace dfnf {

namespace {

struct PcdField {
  std::string name;
  char type = 'F';  ///< I, U or F
  int size = 4;     ///< bytes
  int count = 1;
};

bool to_scalar_type(const PcdField& f, ScalarType& type) {
  if (f.type == 'F' && f.size == 4) type = ScalarType::Float32;
  else if (f.type == 'F' && f.size == 8) type = ScalarType::Float64;
  else if (f.type == 'U' && f.size == 1) type = ScalarType::UInt8;
  else if (f.type == 'U' && f.size == 2) type = ScalarType::UInt16;
  else if (f.type == 'U' && f.size == 4) type = ScalarType::UInt32;
  else if (f.type == 'I' && f.size == 1) type = ScalarType::Int8;
  else if (f.type == 'I' && f.size == 2) type = ScalarType::Int16;
  else if (f.type == 'I' && f.size == 4) type = ScalarType::Int32;
  else return false;
  return true;
}

// The 4 bytes of a packed colour, whatever type the header gave it.
uint32_t packed_colour(const char* bytes) {
  uint32_t v;
  std::memcpy(&v, bytes, 4);
  return v;
}

uint32_t packed_colour_of_text(std::string_view token, const PcdField& f, TextReader& text) {
  double value = 0;
  if (!parse_double(token, value)) text.fail(fmt::format("'{}' is not a number ({})", std::string(token), f.name));
  if (f.type == 'F') {  // PCL prints the float whose bits are the colour
    const float as_float = static_cast<float>(value);
    uint32_t v;
    std::memcpy(&v, &as_float, 4);
    return v;
  }
  if (!(value >= 0 && value <= 4294967295.0)) text.fail(fmt::format("{} {} is not a packed colour", f.name, value));
  return static_cast<uint32_t>(value);
}

}  // namespace

PointCloud read_pcd(std::istream& in, const std::string& file) {
  TextReader header(in, file);
  std::vector<PcdField> fields;
  long width = -1, height = 1, points = -1;
  std::vector<double> viewpoint;
  std::string data;
  bool sized = false, typed = false;
  while (data.empty()) {
    if (!header.next_line(true)) header.fail("PCD header ends without a DATA line");
    const auto& t = header.tokens();
    std::string key(t[0]);
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::toupper(c); });
    auto integers = [&](size_t expected) {
      if (expected && t.size() != expected + 1)
        header.fail(fmt::format("{} needs {} value{}", key, expected, expected > 1 ? "s" : ""));
      std::vector<long> values;
      for (size_t i = 1; i < t.size(); ++i) values.push_back(header.integer(i, key.c_str()));
      return values;
    };
    if (key == "VERSION") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      for (size_t i = 1; i < t.size(); ++i) fields.push_back({std::string(t[i])});
      if (fields.empty()) header.fail("FIELDS names no field");
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (t.size() != fields.size() + 1)
        header.fail(fmt::format("{} has {} values for {} fields", key, t.size() - 1, fields.size()));
      for (size_t i = 0; i < fields.size(); ++i) {
        if (key == "TYPE") {
          if (t[i + 1].size() != 1 || std::string("IUF").find(t[i + 1][0]) == std::string::npos)
            header.fail(fmt::format("TYPE '{}' of field {} is not I, U or F", std::string(t[i + 1]), fields[i].name));
          fields[i].type = t[i + 1][0];
          typed = true;
        } else {
          const long v = header.integer(i + 1, key.c_str());
          if (v < 1 || v > (key == "SIZE" ? 8 : 100000)) header.fail(fmt::format("{} {} of field {} is out of range", key, v, fields[i].name));
          (key == "SIZE" ? fields[i].size : fields[i].count) = static_cast<int>(v);
          sized |= key == "SIZE";
        }
      }
    } else if (key == "WIDTH") {
      width = integers(1)[0];
    } else if (key == "HEIGHT") {
      height = integers(1)[0];
    } else if (key == "POINTS") {
      points = integers(1)[0];
    } else if (key == "VIEWPOINT") {
      if (t.size() != 8) header.fail("VIEWPOINT needs 7 values: tx ty tz qw qx qy qz");
      for (size_t i = 1; i < 8; ++i) viewpoint.push_back(header.number(i, "VIEWPOINT"));
    } else if (key == "DATA") {
      if (t.size() != 2) header.fail("expected DATA ascii or DATA binary");
      data = std::string(t[1]);
      if (data == "binary_compressed")
        header.fail("DATA binary_compressed is not supported: convert the file first "
                    "(pcl_convert_pcd_ascii_binary FILE out.pcd 1)");
      if (data != "ascii" && data != "binary") header.fail("unknown DATA '" + data + "' (ascii or binary)");
    } else {
      header.fail("unknown PCD header keyword '" + std::string(t[0]) + "'");
    }
  }
  if (fields.empty()) header.fail("PCD header has no FIELDS line");
  if (!sized || !typed) header.fail("PCD header needs SIZE and TYPE lines");
  if (width < 0 || height < 0) header.fail("PCD header needs WIDTH (and HEIGHT) of 0 or more");
  if (points < 0) points = width * height;
  if (points != width * height)
    header.fail(fmt::format("POINTS {} is not WIDTH × HEIGHT = {}", points, width * height));
  std::vector<ScalarType> types(fields.size());
  size_t record = 0;
  int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, icolour = -1;
  for (size_t i = 0; i < fields.size(); ++i) {
    const PcdField& f = fields[i];
    if (!to_scalar_type(f, types[i]))
      header.fail(fmt::format("field {}: TYPE {} with SIZE {} is not a PCD type", f.name, f.type, f.size));
    record += static_cast<size_t>(f.size) * f.count;
    const int at = static_cast<int>(i);
    const bool single = f.count == 1;
    if (f.name == "x" && single) ix = at;
    else if (f.name == "y" && single) iy = at;
    else if (f.name == "z" && single) iz = at;
    else if (f.name == "normal_x" && single) inx = at;
    else if (f.name == "normal_y" && single) iny = at;
    else if (f.name == "normal_z" && single) inz = at;
    else if ((f.name == "rgb" || f.name == "rgba") && single && f.size == 4) icolour = at;
  }
  if (ix < 0 || iy < 0 || iz < 0) throw Error(file + ": PCD has no x, y and z fields");
  const bool normals = inx >= 0 && iny >= 0 && inz >= 0;
  const bool alpha = icolour >= 0 && fields[icolour].name == "rgba";
  // Header counts are not trusted for allocation: a binary body must hold them.
  const size_t n = static_cast<size_t>(points);
  if (data == "binary") {
    const std::streampos here = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff remaining = in.tellg() - here;
    in.seekg(here);
    if (static_cast<double>(n) * record > static_cast<double>(remaining))
      throw Error(fmt::format("{}: truncated binary PCD: {} points of {} bytes need {} bytes, {} follow", file, n,
                              record, n * record, remaining));
  }

  // [field][element of COUNT][point]
  std::vector<std::vector<std::vector<double>>> values(fields.size());
  std::vector<uint32_t> colours;
  for (size_t i = 0; i < fields.size(); ++i)
    if (static_cast<int>(i) != icolour) values[i].assign(fields[i].count, std::vector<double>());
  PointCloud cloud;
  cloud.points.resize(n);
  if (normals) cloud.normals.resize(n);
  auto store = [&](size_t point, size_t i, int element, double v) {
    values[i][element].push_back(v);
    const int at = static_cast<int>(i);
    if (at == ix || at == iy || at == iz) cloud.points[point][at == ix ? 0 : at == iy ? 1 : 2] = v;
    if (normals && (at == inx || at == iny || at == inz)) cloud.normals[point][at == inx ? 0 : at == iny ? 1 : 2] = v;
  };
  if (data == "ascii") {
    TextReader& text = header;  // the body goes on from the header's lines
    for (size_t p = 0; p < n; ++p) {
      if (!text.next_line(false))
        throw Error(fmt::format("{}: PCD ends early: {} of {} points", file, p, n));
      size_t token = 0;
      for (size_t i = 0; i < fields.size(); ++i)
        for (int e = 0; e < fields[i].count; ++e, ++token) {
          if (token >= text.tokens().size())
            text.fail(fmt::format("point {} has {} values, the header declares more", p, text.tokens().size()));
          if (static_cast<int>(i) == icolour) colours.push_back(packed_colour_of_text(text.tokens()[token], fields[i], text));
          else {
            const double value = text.number(token, fields[i].name.c_str(), false);
            store(p, i, e, types[i] == ScalarType::Float32 ? static_cast<double>(static_cast<float>(value)) : value);
          }
        }
      if (token != text.tokens().size())
        text.fail(fmt::format("point {} has {} values, the header declares {}", p, text.tokens().size(), token));
    }
  } else {
    std::vector<char> bytes(record);
    for (size_t p = 0; p < n; ++p) {
      if (!in.read(bytes.data(), static_cast<std::streamsize>(record)))
        throw Error(fmt::format("{}: truncated binary PCD: it ends at point {} of {}", file, p, n));
      const char* at = bytes.data();
      for (size_t i = 0; i < fields.size(); ++i)
        for (int e = 0; e < fields[i].count; ++e, at += fields[i].size) {
          if (static_cast<int>(i) == icolour) colours.push_back(packed_colour(at));
          else store(p, i, e, decode_scalar(at, types[i]));
        }
    }
  }
  for (size_t p = 0; p < n; ++p)
    if (!cloud.points[p].allFinite())
      throw Error(fmt::format("{}: point {} has a non-finite coordinate ({}, {}, {}); an organised cloud's empty pixels "
                              "must be removed first (PCL: removeNaNFromPointCloud)",
                              file, p, cloud.points[p].x(), cloud.points[p].y(), cloud.points[p].z()));
  for (size_t i = 0; i < fields.size(); ++i) {
    const int at = static_cast<int>(i);
    if (at == icolour) {
      const char* names[4] = {"red", "green", "blue", "alpha"};
      const int shifts[4] = {16, 8, 0, 24};
      for (int c = 0; c < (alpha ? 4 : 3); ++c) {
        std::vector<double> channel(n);
        for (size_t p = 0; p < n; ++p) channel[p] = (colours[p] >> shifts[c]) & 0xFFu;
        cloud.scalars.push_back({names[c], std::move(channel), ScalarType::UInt8});
      }
      continue;
    }
    if (at == ix || at == iy || at == iz || (normals && (at == inx || at == iny || at == inz))) continue;
    if (fields[i].name == "_") continue;  // padding
    for (int e = 0; e < fields[i].count; ++e) {
      const std::string name = fields[i].count == 1 ? fields[i].name : fmt::format("{}_{}", fields[i].name, e);
      cloud.scalars.push_back({name, std::move(values[i][e]), types[i]});
    }
  }
  if (viewpoint.size() == 7) {
    const bool pcl_default = viewpoint == std::vector<double>{0, 0, 0, 1, 0, 0, 0};
    if (!pcl_default) cloud.viewpoint = Vec3(viewpoint[0], viewpoint[1], viewpoint[2]);
  }
  return cloud;
}

namespace {

template <class T>
void put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

struct PcdType {
  char type;
  int size;
};

PcdType pcd_type(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return {'I', 1};
    case ScalarType::UInt8: return {'U', 1};
    case ScalarType::Int16: return {'I', 2};
    case ScalarType::UInt16: return {'U', 2};
    case ScalarType::Int32: return {'I', 4};
    case ScalarType::UInt32: return {'U', 4};
    case ScalarType::Float32: return {'F', 4};
    case ScalarType::Float64: return {'F', 8};
  }
  return {'F', 4};
}

}  // namespace

namespace {

// The fields as PCD writes them: red, green, blue (all uchar) packed into `rgb`, then the others.
struct PcdLayout {
  const ScalarField* channel[3] = {nullptr, nullptr, nullptr};
  bool rgb = false;
  std::vector<const ScalarField*> others;
};

PcdLayout pcd_layout(const PointCloud& cloud) {
  const size_t n = cloud.size();
  if (cloud.has_normals() && cloud.normals.size() != n)
    throw Error(fmt::format("cannot write PCD: {} normals for {} points", cloud.normals.size(), n));
  PcdLayout layout;
  layout.channel[0] = cloud.find_scalar("red");
  layout.channel[1] = cloud.find_scalar("green");
  layout.channel[2] = cloud.find_scalar("blue");
  layout.rgb = std::all_of(layout.channel, layout.channel + 3,
                           [](const ScalarField* f) { return f && f->type == ScalarType::UInt8; });
  for (const auto& field : cloud.scalars) {
    if (field.values.size() != n)
      throw Error(fmt::format("cannot write PCD: scalar '{}' has {} values for {} points", field.name, field.values.size(), n));
    if (!(layout.rgb && std::find(layout.channel, layout.channel + 3, &field) != layout.channel + 3))
      layout.others.push_back(&field);
  }
  return layout;
}

}  // namespace

void write_pcd_header(std::ostream& out, size_t n, const PointCloud& cloud, bool float_coordinates) {
  const PcdLayout layout = pcd_layout(cloud);
  const ScalarType coordinate = float_coordinates ? ScalarType::Float32 : ScalarType::Float64;
  std::string names = "x y z", sizes, types, counts;
  if (cloud.has_normals()) names += " normal_x normal_y normal_z";
  const int axes = cloud.has_normals() ? 6 : 3;
  for (int k = 0; k < axes; ++k) {
    sizes += fmt::format(" {}", pcd_type(coordinate).size);
    types += fmt::format(" {}", pcd_type(coordinate).type);
    counts += " 1";
  }
  if (layout.rgb) {
    names += " rgb";
    sizes += " 4";
    types += " F";  // PCL's PointXYZRGB convention: the colour's bits in a float
    counts += " 1";
  }
  for (const ScalarField* f : layout.others) {
    names += " " + f->name;
    sizes += fmt::format(" {}", pcd_type(f->type).size);
    types += fmt::format(" {}", pcd_type(f->type).type);
    counts += " 1";
  }
  const Vec3 view = cloud.viewpoint.value_or(Vec3::Zero());
  out << "# .PCD v0.7 - Point Cloud Data file format (written by dfnf)\nVERSION 0.7\nFIELDS " << names << "\nSIZE"
      << sizes << "\nTYPE" << types << "\nCOUNT" << counts << "\nWIDTH " << n << "\nHEIGHT 1\n"
      << fmt::format("VIEWPOINT {} {} {} 1 0 0 0\n", view.x(), view.y(), view.z()) << "POINTS " << n
      << "\nDATA binary\n";
}

void write_pcd_rows(std::ostream& out, const PointCloud& cloud, bool float_coordinates) {
  const PcdLayout layout = pcd_layout(cloud);
  const ScalarType coordinate = float_coordinates ? ScalarType::Float32 : ScalarType::Float64;
  const auto& channel = layout.channel;
  for (size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) put_scalar(out, cloud.points[i][k], coordinate);
    if (cloud.has_normals())
      for (int k = 0; k < 3; ++k) put_scalar(out, cloud.normals[i][k], coordinate);
    if (layout.rgb) {
      const uint32_t packed = (static_cast<uint32_t>(integer_value(channel[0]->values[i], ScalarType::UInt8)) << 16) |
                              (static_cast<uint32_t>(integer_value(channel[1]->values[i], ScalarType::UInt8)) << 8) |
                              static_cast<uint32_t>(integer_value(channel[2]->values[i], ScalarType::UInt8));
      put(out, packed);
    }
    for (const ScalarField* f : layout.others) put_scalar(out, f->values[i], f->type);
  }
}

void write_pcd(std::ostream& out, const PointCloud& cloud, bool float_coordinates) {
  write_pcd_header(out, cloud.size(), cloud, float_coordinates);
  write_pcd_rows(out, cloud, float_coordinates);
}

}  // namespace dfnf
