#pragma once
/// \file
/// Reads a triangle mesh from OFF, OBJ or PLY (by file extension). Polygons are
/// triangulated by ear clipping in their plane (io/triangulate_polygon.h). Errors name the file and the line (or the PLY record).
#include <istream>
#include <string>

#include "core/triangle_mesh.h"

namespace dfnf {

/// Throws dfnf::Error for an unreadable or malformed file, an unknown extension, a
/// non-finite coordinate, a face index out of range, or a mesh with no faces.
TriangleMesh read_mesh(const std::string& path);

/// The individual formats; `file` names the stream in messages. With `require_faces` false
/// the OFF/OBJ readers accept vertex-only files (used for point clouds).
TriangleMesh read_off(std::istream& in, const std::string& file, bool require_faces = true);
TriangleMesh read_obj(std::istream& in, const std::string& file, bool require_faces = true);

/// Writes OFF (ASCII, exact doubles) or PLY by extension, atomically.
void write_mesh(const std::string& path, const TriangleMesh& mesh);

/// Lower-cased extension of `path` without the dot ("off", "ply", ...).
std::string file_extension(const std::string& path);

}  // namespace dfnf
