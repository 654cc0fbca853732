#include "io/point_cloud_io.h"

#include <fmt/format.h>

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/input_file.h"
#include "io/read_mesh.h"
#include "io/text_reader.h"

namespace dfnf {

namespace {

PointCloud read_xyz(std::istream& in, const std::string& file) {
  TextReader text(in, file);
  PointCloud cloud;
  size_t columns = 0;
  while (text.next_line()) {
    const size_t n = text.tokens().size();
    if (columns == 0) {
      if (n != 3 && n != 6) text.fail(fmt::format("expected 3 (x y z) or 6 (x y z nx ny nz) columns, found {}", n));
      columns = n;
    } else if (n != columns) {
      text.fail(fmt::format("expected {} columns like the first line, found {}", columns, n));
    }
    cloud.points.emplace_back(text.number(0, "x"), text.number(1, "y"), text.number(2, "z"));
    if (columns == 6) cloud.normals.emplace_back(text.number(3, "nx"), text.number(4, "ny"), text.number(5, "nz"));
  }
  return cloud;
}

}  // namespace

PointCloud read_point_cloud(const std::string& path) {
  const std::string ext = file_extension(path);
  std::ifstream in =
      open_input_file(path, "point cloud file", ext == "ply" ? InputKind::MaybeBinary : InputKind::Text);
  PointCloud cloud;
  if (ext == "xyz" || ext == "txt" || ext == "pts") cloud = read_xyz(in, path);
  else if (ext == "ply") cloud = ply_to_point_cloud(read_ply(in, path), path);
  else if (ext == "off") cloud.points = read_off(in, path, false).vertices;
  else if (ext == "obj") cloud.points = read_obj(in, path, false).vertices;
  else throw Error(path + ": unknown point cloud format '." + ext + "' (use .xyz, .ply, .off or .obj)");
  if (cloud.points.empty()) throw Error(path + ": the file holds no points");
  check_coordinate_range(cloud.points, path);
  return cloud;
}

void write_point_cloud(const std::string& path, const PointCloud& cloud, const PlyWriteOptions& options) {
  const std::string ext = file_extension(path);
  if (ext != "ply" && ext != "xyz")
    throw Error(path + ": cannot write point cloud format '." + ext + "' (use .ply or .xyz)");
  if (cloud.has_normals() && cloud.normals.size() != cloud.size())
    throw Error(fmt::format("{}: {} normals for {} points", path, cloud.normals.size(), cloud.size()));
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "ply") return write_ply_point_cloud(out, cloud, options);
    fmt::memory_buffer line;
    for (size_t i = 0; i < cloud.size(); ++i) {
      line.clear();
      const Vec3& p = cloud.points[i];
      fmt::format_to(std::back_inserter(line), "{} {} {}", p.x(), p.y(), p.z());
      if (cloud.has_normals()) {
        const Vec3& n = cloud.normals[i];
        fmt::format_to(std::back_inserter(line), " {} {} {}", n.x(), n.y(), n.z());
      }
      line.push_back('\n');
      out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
  });
}

}  // namespace dfnf
