#pragma once
/// \file
/// Reading and writing point clouds.
///
/// Read: `.xyz`, `.txt`, `.pts` and `.csv` (io/text_cloud.h: one point per line, the columns
/// mapped by convention, by a CSV header or by a column map), `.ply` (ASCII or binary, with
/// normals and every other vertex property), `.pcd` (io/pcd_format.h: ASCII or binary), and
/// the vertices of `.off` / `.obj` files.
/// Write: `.ply` (binary little-endian by default; ASCII on request; every field with its
/// type), `.pcd` (binary; red, green, blue packed into `rgb`) and `.xyz` (x y z [nx ny nz],
/// shortest exact decimal), atomically: a temporary file, then a rename.
#include <functional>
#include <string>

#include "core/point_cloud.h"
#include "io/ply_format.h"

namespace dfnf {

struct CloudReadOptions {
  std::string columns;  ///< text formats: a column map such as "x,y,z,i,r,g,b" ("" = by convention)
};

/// Coordinates and normals: double keeps a round trip exact; float is what PCL's point types
/// hold. Default: double for PLY and XYZ, float for PCD.
enum class CoordinatePrecision { Default, Float, Double };

struct CloudWriteOptions {
  bool binary = true;  ///< PLY: binary_little_endian; false writes ASCII
  CoordinatePrecision precision = CoordinatePrecision::Default;
};

/// The extensions read_point_cloud() and write_point_cloud() accept.
inline const char* const kReadableCloudExtensions = ".xyz, .txt, .pts, .csv, .ply, .pcd, .off or .obj";
inline const char* const kWritableCloudExtensions = ".ply, .pcd or .xyz";

/// Throws dfnf::Error naming the file and line for an unreadable or malformed file, NaN or
/// infinite coordinates, an unknown extension, or an empty cloud.
PointCloud read_point_cloud(const std::string& path, const CloudReadOptions& options = {});

/// Throws dfnf::Error for an unknown extension or a failed write; the target is untouched then.
/// XYZ keeps positions and normals only; PLY and PCD also keep the scalar fields.
void write_point_cloud(const std::string& path, const PointCloud& cloud, const CloudWriteOptions& options = {});

/// The same for a cloud of `total` points made chunk by chunk, so that it is never whole in
/// memory: `chunk(first, count)` returns rows [first, first + count), valid until the next
/// call, every chunk with the same fields (the header takes them, and any viewpoint, from the
/// first). Atomic as above.
using CloudChunk = std::function<const PointCloud&(size_t first, size_t count)>;
void write_point_cloud_in_chunks(const std::string& path, size_t total, const CloudChunk& chunk,
                                 const CloudWriteOptions& options = {}, size_t chunk_size = 1 << 18);

}  // namespace dfnf
