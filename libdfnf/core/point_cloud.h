#pragma once
/// \file
/// A point cloud: N positions, optionally N normals, and named per-point scalar fields
/// (colour, intensity, quality, label, ...) that PLY viewers such as MeshLab and CloudCompare
/// can colour by. A field keeps the type it is stored with in a PLY file, so that a file's own
/// attributes (uchar red green blue, ushort intensity, double gps_time) are written back as
/// they were read.
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace dfnf {

/// A PLY scalar type. Values are held as double whatever the type: every type round-trips.
enum class ScalarType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

/// The PLY name of a type ("uchar", "float", ...).
const char* scalar_type_name(ScalarType type);

struct ScalarField {
  std::string name;
  std::vector<double> values;  ///< N
  ScalarType type = ScalarType::Float32;
};

struct PointCloud {
  Points points;                     ///< N×3
  Normals normals;                   ///< N×3 or empty
  std::vector<ScalarField> scalars;  ///< each of length N, in file order
  std::optional<Vec3> viewpoint;     ///< the scanner's position, when the file gives one (PCD VIEWPOINT)

  size_t size() const { return points.size(); }
  bool has_normals() const { return !normals.empty(); }
  /// The field called `name`, or nullptr.
  const ScalarField* find_scalar(const std::string& name) const;
  /// Adds a field, or replaces the one of that name in its place; throws dfnf::Error if
  /// `values` is not of length N.
  void set_scalar(const std::string& name, std::vector<double> values, ScalarType type = ScalarType::Float32);
  void set_scalar(const std::string& name, const std::vector<float>& values, ScalarType type = ScalarType::Float32);
};

}  // namespace dfnf
