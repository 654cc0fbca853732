#pragma once
/// \file
/// PLY reading (ASCII, binary little- and big-endian) and writing (ASCII or binary
/// little-endian). The reader keeps every element and property, so that meshes, clouds with
/// normals and clouds with extra scalar properties all come from the same parse.
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/point_cloud.h"
#include "core/triangle_mesh.h"

namespace dfnf {

struct PlyElementData {
  std::string name;
  size_t count = 0;
  std::vector<std::string> scalar_names;
  std::vector<ScalarType> scalar_types;            ///< [property], as the header declares it
  std::vector<std::vector<double>> scalar_values;  ///< [property][record]
  std::vector<std::string> list_names;
  std::vector<std::vector<size_t>> list_offsets;   ///< [property][record+1] into list_values
  std::vector<std::vector<long>> list_values;      ///< [property][flattened items]

  /// Index of the scalar property `name` in scalar_names, or -1.
  int scalar_index(const std::string& name) const;
  int list_index(const std::string& name) const;
};

struct PlyData {
  std::vector<PlyElementData> elements;
  const PlyElementData* find(const std::string& name) const;
};

/// Parses a whole PLY stream. `file` names it in errors, which give the header line or the
/// element record that is wrong (for example a truncated binary body).
PlyData read_ply(std::istream& in, const std::string& file);

/// The vertex element as a cloud: x,y,z; nx,ny,nz when present; every other vertex scalar
/// property as a ScalarField of its declared type, in file order. Throws if x, y or z is
/// missing or not finite.
PointCloud ply_to_point_cloud(const PlyData& ply, const std::string& file);
/// Vertices and faces (list vertex_indices or vertex_index), fan-triangulated.
TriangleMesh ply_to_mesh(const PlyData& ply, const std::string& file);

struct PlyWriteOptions {
  bool binary = true;              ///< binary_little_endian; false writes ASCII
  bool float_coordinates = false;  ///< x,y,z,nx,ny,nz as float (for PCL's typed loaders), not double
};

/// Writes x,y,z and nx,ny,nz as double by default (so that a round trip is exact), then each
/// scalar field as a vertex property of its own type, in order. An integer field's values are
/// rounded and clamped into the type's range (NaN writes 0).
void write_ply_point_cloud(std::ostream& out, const PointCloud& cloud, const PlyWriteOptions& options = {});
/// The same in pieces, for a cloud written chunk by chunk: the header of `total` points with
/// the fields of `layout` (its rows are not written), then the rows of each chunk, whose fields
/// are the layout's.
void write_ply_point_cloud_header(std::ostream& out, size_t total, const PointCloud& layout, const PlyWriteOptions& options);
void write_ply_point_cloud_rows(std::ostream& out, const PointCloud& rows, const PlyWriteOptions& options);
void write_ply_mesh(std::ostream& out, const TriangleMesh& mesh, const PlyWriteOptions& options = {});

}  // namespace dfnf
