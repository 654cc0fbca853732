#pragma once
/// \file
/// Text point clouds, one point per line. What each column holds comes from a column map, or
/// else from the format's convention:
///   - `.xyz`, `.txt`: x y z, or x y z nx ny nz when every row's last three numbers form a unit
///     vector (length within 1e-3 of 1); any other layout needs a column map.
///   - `.pts` (Leica): an optional count line before each block of points, then x y z,
///     x y z intensity, x y z r g b or x y z intensity r g b.
///   - `.csv`: columns separated by commas or semicolons. A first line of names maps them
///     (x, y, z, nx, ny, nz, normal_x, r, g, b, red, ..., in any case, with CloudCompare's
///     leading "//" allowed); without one, the `.xyz` rules apply.
///
/// A column map is a comma-separated list with one name per column: x, y, z (required);
/// nx, ny, nz or normal_x, normal_y, normal_z (all three or none); r, g, b or red, green, blue;
/// i or intensity; `_` skips the column; any other name keeps the column as a field of that
/// name. Colour columns become uchar fields `red`, `green`, `blue` when every value is an
/// integer in 0..255; every other kept column becomes a float field, or a double one where
/// float would change a value. x, y, z and the normals must be finite; other fields may not be.
#include <istream>
#include <string>

#include "core/point_cloud.h"

namespace dfnf {

enum class TextCloudFormat { Xyz, Pts, Csv };

/// Reads every point of `in`. `columns` is a column map ("" = the format's convention).
/// Throws dfnf::Error naming `file` and the line for a malformed row, a row whose column count
/// differs from the first one's, a PTS block longer or shorter than its count line, normals
/// that are not unit vectors without a column map, or a malformed column map.
PointCloud read_text_cloud(std::istream& in, const std::string& file, TextCloudFormat format,
                           const std::string& columns = "");

/// Throws the error read_text_cloud() would give for a malformed column map, before any work.
void check_column_map(const std::string& columns);

}  // namespace dfnf
