#include "io/read_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/input_file.h"
#include "io/ply_format.h"
#include "io/text_reader.h"
#include "io/triangulate_polygon.h"

namespace dfnf {

std::string file_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {

// Appends the triangles of a polygon whose indices have been validated (ear clipping, so that
// a concave face is covered exactly).
void add_polygon(const std::vector<long>& polygon, TriangleMesh& mesh) {
  for (const auto& t : triangulate_polygon(polygon, mesh.vertices)) mesh.faces.push_back({t[0], t[1], t[2]});
}

}  // namespace

TriangleMesh read_off(std::istream& in, const std::string& file, bool require_faces) {
  TextReader text(in, file);
  if (!text.next_line()) throw Error(file + ": empty file (expected an OFF header)");
  // Header keyword: OFF, COFF, NOFF, CNOFF ...; counts may follow on the same line.
  std::string_view keyword = text.tokens()[0];
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    text.fail("not an OFF file (the first line must be 'OFF')");
  const bool has_normals = keyword.find('N') != std::string_view::npos;
  size_t first = 1;
  if (text.tokens().size() == 1) {
    if (!text.next_line()) text.fail("OFF header has no vertex and face counts");
    first = 0;
  }
  const long nv = text.integer(first, "vertex count");
  const long nf = text.integer(first + 1, "face count");
  if (nv < 0 || nf < 0) text.fail("negative vertex or face count");
  TriangleMesh mesh;
  // Header counts are not trusted for allocation: the file's own lines bound the growth.
  constexpr long kReserveCap = 1 << 20;
  mesh.vertices.reserve(static_cast<size_t>(std::min(nv, kReserveCap)));
  for (long i = 0; i < nv; ++i) {
    if (!text.next_line()) throw Error(fmt::format("{}: file ends after {} of {} vertices", file, i, nv));
    mesh.vertices.emplace_back(text.number(0, "x"), text.number(1, "y"), text.number(2, "z"));
  }
  (void)has_normals;  // vertex normals, if any, follow x y z on the line and are not needed
  std::vector<long> polygon;
  mesh.faces.reserve(static_cast<size_t>(std::min(nf, kReserveCap)));
  for (long f = 0; f < nf; ++f) {
    if (!text.next_line()) throw Error(fmt::format("{}: file ends after {} of {} faces", file, f, nf));
    const long n = text.integer(0, "face vertex count");
    if (n < 3) text.fail(fmt::format("face has {} vertices; a face needs at least 3", n));
    if (static_cast<size_t>(n) >= text.tokens().size())
      text.fail(fmt::format("face has {} vertices but the line lists {}", n, text.tokens().size() - 1));
    polygon.resize(static_cast<size_t>(n));
    for (long k = 0; k < n; ++k) {
      polygon[k] = text.integer(static_cast<size_t>(k + 1), "face vertex index");
      if (polygon[k] < 0 || polygon[k] >= nv)
        text.fail(fmt::format("face vertex index {} is out of range (the file has {} vertices)", polygon[k], nv));
    }
    add_polygon(polygon, mesh);
  }
  if (require_faces && mesh.faces.empty()) throw Error(file + ": mesh has no faces");
  return mesh;
}

TriangleMesh read_obj(std::istream& in, const std::string& file, bool require_faces) {
  TextReader text(in, file);
  TriangleMesh mesh;
  std::vector<long> polygon;
  while (text.next_line()) {
    const auto& t = text.tokens();
    if (t[0] == "v") {
      mesh.vertices.emplace_back(text.number(1, "x"), text.number(2, "y"), text.number(3, "z"));
    } else if (t[0] == "f") {
      if (t.size() < 4) text.fail("face needs at least 3 vertices");
      polygon.clear();
      const long nv = static_cast<long>(mesh.vertices.size());
      for (size_t k = 1; k < t.size(); ++k) {
        long index = 0;
        const std::string_view token = t[k].substr(0, t[k].find('/'));  // "v/vt/vn" -> v
        if (!parse_integer(token, index) || index == 0) text.fail("bad face vertex '" + std::string(t[k]) + "'");
        index = index > 0 ? index - 1 : nv + index;  // OBJ is 1-based; negative counts back
        if (index < 0 || index >= nv)
          text.fail(fmt::format("face vertex '{}' is out of range ({} vertices so far)", std::string(t[k]), nv));
        polygon.push_back(index);
      }
      add_polygon(polygon, mesh);
    }
  }
  if (mesh.vertices.empty()) throw Error(file + ": no vertices ('v' lines) found");
  if (require_faces && mesh.faces.empty()) throw Error(file + ": mesh has no faces ('f' lines)");
  return mesh;
}

TriangleMesh read_mesh(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw Error(path + ": unknown mesh format '." + ext + "' (use .off, .obj or .ply)");
  std::ifstream in = open_input_file(path, "mesh file", ext == "ply" ? InputKind::MaybeBinary : InputKind::Text);
  TriangleMesh mesh;
  if (ext == "off") mesh = read_off(in, path);
  else if (ext == "obj") mesh = read_obj(in, path);
  else mesh = ply_to_mesh(read_ply(in, path), path);
  if (mesh.faces.empty()) throw Error(path + ": mesh has no faces");
  check_coordinate_range(mesh.vertices, path);
  return mesh;
}

void write_mesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = file_extension(path);
  if (ext != "off" && ext != "ply") throw Error(path + ": cannot write mesh format '." + ext + "' (use .off or .ply)");
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "ply") return write_ply_mesh(out, mesh);
    out << "OFF\n" << mesh.vertices.size() << " " << mesh.faces.size() << " 0\n";
    for (const Vec3& v : mesh.vertices) out << fmt::format("{} {} {}\n", v.x(), v.y(), v.z());
    for (const auto& f : mesh.faces) out << fmt::format("3 {} {} {}\n", f[0], f[1], f[2]);
  });
}

}  // namespace dfnf
