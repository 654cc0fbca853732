#include "io/point_cloud_io.h"

#include <fmt/format.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/input_file.h"
#include "io/pcd_format.h"
#include "io/read_mesh.h"
#include "io/text_cloud.h"

namespace dfnf {

PointCloud read_point_cloud(const std::string& path, const CloudReadOptions& options) {
  const std::string ext = file_extension(path);
  const bool text = ext == "xyz" || ext == "txt" || ext == "pts" || ext == "csv";
  if (!text && !options.columns.empty())
    throw Error(path + ": --columns applies to text clouds (.xyz, .txt, .pts, .csv), not to '." + ext + "'");
  const bool maybe_binary = ext == "ply" || ext == "pcd";
  std::ifstream in = open_input_file(path, "point cloud file", maybe_binary ? InputKind::MaybeBinary : InputKind::Text);
  PointCloud cloud;
  if (ext == "xyz" || ext == "txt") cloud = read_text_cloud(in, path, TextCloudFormat::Xyz, options.columns);
  else if (ext == "pts") cloud = read_text_cloud(in, path, TextCloudFormat::Pts, options.columns);
  else if (ext == "csv") cloud = read_text_cloud(in, path, TextCloudFormat::Csv, options.columns);
  else if (ext == "ply") cloud = ply_to_point_cloud(read_ply(in, path), path);
  else if (ext == "pcd") cloud = read_pcd(in, path);
  else if (ext == "off") cloud.points = read_off(in, path, false).vertices;
  else if (ext == "obj") cloud.points = read_obj(in, path, false).vertices;
  else throw Error(path + ": unknown point cloud format '." + ext + "' (use " + kReadableCloudExtensions + ")");
  if (cloud.points.empty()) throw Error(path + ": the file holds no points");
  check_coordinate_range(cloud.points, path);
  return cloud;
}

namespace {

void write_xyz_rows(std::ostream& out, const PointCloud& cloud, bool float_coordinates) {
  fmt::memory_buffer line;
  for (size_t i = 0; i < cloud.size(); ++i) {
    line.clear();
    const auto put = [&](const Vec3& v, const char* format) {
      if (float_coordinates)
        fmt::format_to(std::back_inserter(line), fmt::runtime(format), float(v.x()), float(v.y()), float(v.z()));
      else
        fmt::format_to(std::back_inserter(line), fmt::runtime(format), v.x(), v.y(), v.z());
    };
    put(cloud.points[i], "{} {} {}");
    if (cloud.has_normals()) put(cloud.normals[i], " {} {} {}");
    line.push_back('\n');
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

}  // namespace

void write_point_cloud(const std::string& path, const PointCloud& cloud, const CloudWriteOptions& options) {
  if (cloud.has_normals() && cloud.normals.size() != cloud.size())
    throw Error(fmt::format("{}: {} normals for {} points", path, cloud.normals.size(), cloud.size()));
  write_point_cloud_in_chunks(
      path, cloud.size(), [&](size_t, size_t) -> const PointCloud& { return cloud; }, options, cloud.size());
}

void write_point_cloud_in_chunks(const std::string& path, size_t total, const CloudChunk& chunk,
                                 const CloudWriteOptions& options, size_t chunk_size) {
  const std::string ext = file_extension(path);
  if (ext != "ply" && ext != "xyz" && ext != "pcd")
    throw Error(path + ": cannot write point cloud format '." + ext + "' (use " + kWritableCloudExtensions + ")");
  chunk_size = std::max<size_t>(chunk_size, 1);
  write_file_atomically(path, [&](std::ostream& out) {
    const bool float_coordinates = options.precision == CoordinatePrecision::Float ||
                                   (options.precision == CoordinatePrecision::Default && ext == "pcd");
    const PlyWriteOptions ply{options.binary, float_coordinates};
    bool layout_normals = false;
    std::vector<std::pair<std::string, ScalarType>> layout;
    for (size_t first = 0; first < total || first == 0; first += chunk_size) {
      const size_t count = std::min(chunk_size, total - first);
      const PointCloud& rows = chunk(first, count);
      if (rows.size() != count)
        throw Error(fmt::format("{}: a chunk of {} points where {} were due", path, rows.size(), count));
      if (rows.has_normals() && rows.normals.size() != count)
        throw Error(fmt::format("{}: {} normals for {} points", path, rows.normals.size(), count));
      if (first == 0) {
        layout_normals = rows.has_normals();
        for (const ScalarField& field : rows.scalars) layout.emplace_back(field.name, field.type);
      } else {
        bool same = rows.has_normals() == layout_normals && rows.scalars.size() == layout.size();
        for (size_t f = 0; same && f < layout.size(); ++f)
          same = rows.scalars[f].name == layout[f].first && rows.scalars[f].type == layout[f].second;
        if (!same) throw Error(path + ": a chunk whose fields differ from the first chunk's");
      }
      if (ext == "ply") {
        if (first == 0) write_ply_point_cloud_header(out, total, rows, ply);
        write_ply_point_cloud_rows(out, rows, ply);
      } else if (ext == "pcd") {
        if (first == 0) write_pcd_header(out, total, rows, float_coordinates);
        write_pcd_rows(out, rows, float_coordinates);
      } else {
        write_xyz_rows(out, rows, float_coordinates);
      }
      if (total == 0) break;
    }
  });
}

}  // namespace dfnf
