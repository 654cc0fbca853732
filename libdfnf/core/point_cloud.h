#pragma once
/// \file
/// A point cloud: N positions, optionally N normals, and named per-point scalar fields
/// (label, score, error, ...) that PLY viewers such as MeshLab and CloudCompare can color by.
#include <string>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct ScalarField {
  std::string name;
  std::vector<float> values;  ///< N
};

struct PointCloud {
  Points points;                     ///< N×3
  Normals normals;                   ///< N×3 or empty
  std::vector<ScalarField> scalars;  ///< each of length N, in file order

  size_t size() const { return points.size(); }
  bool has_normals() const { return !normals.empty(); }
  /// The field called `name`, or nullptr.
  const ScalarField* find_scalar(const std::string& name) const;
  /// Adds (or replaces) a field; throws dfnf::Error if `values` is not of length N.
  void set_scalar(const std::string& name, std::vector<float> values);
};

}  // namespace dfnf
