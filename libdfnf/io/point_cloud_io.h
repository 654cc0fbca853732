#pragma once
/// \file
/// Reading and writing point clouds.
///
/// Read: `.xyz`/`.txt`/`.pts` (x y z [nx ny nz] per line), `.ply` (ASCII or binary, with
/// normals and extra scalar properties), and the vertices of `.off` / `.obj` files.
/// Write: `.xyz` (x y z [nx ny nz], shortest exact decimal) and `.ply` (binary little-endian by
/// default; ASCII on request), atomically: a temporary file, then a rename.
#include <string>

#include "core/point_cloud.h"
#include "io/ply_format.h"

namespace dfnf {

/// Throws dfnf::Error naming the file and line for an unreadable or malformed file, NaN or
/// infinite coordinates, an unknown extension, or an empty cloud.
PointCloud read_point_cloud(const std::string& path);

/// Throws dfnf::Error for an unknown extension or a failed write; the target is untouched then.
/// XYZ keeps positions and normals only; PLY also keeps the scalar fields.
void write_point_cloud(const std::string& path, const PointCloud& cloud, const PlyWriteOptions& options = {});

}  // namespace dfnf
