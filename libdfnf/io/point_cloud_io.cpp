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

void write_point_cloud(const std::string& path, const PointCloud& cloud, const CloudWriteOptions& options) {
  const std::string ext = file_extension(path);
  if (ext != "ply" && ext != "xyz" && ext != "pcd")
    throw Error(path + ": cannot write point cloud format '." + ext + "' (use " + kWritableCloudExtensions + ")");
  if (cloud.has_normals() && cloud.normals.size() != cloud.size())
    throw Error(fmt::format("{}: {} normals for {} points", path, cloud.normals.size(), cloud.size()));
  write_file_atomically(path, [&](std::ostream& out) {
    const bool float_coordinates = options.precision == CoordinatePrecision::Float ||
                                   (options.precision == CoordinatePrecision::Default && ext == "pcd");
    if (ext == "ply") return write_ply_point_cloud(out, cloud, {options.binary, float_coordinates});
    if (ext == "pcd") return write_pcd(out, cloud, float_coordinates);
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
  });
}

}  // namespace dfnf
