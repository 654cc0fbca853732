#include "core/point_cloud.h"

#include "core/error.h"

namespace dfnf {

const ScalarField* PointCloud::find_scalar(const std::string& name) const {
  for (const auto& field : scalars)
    if (field.name == name) return &field;
  return nullptr;
}

const char* scalar_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::Int8: return "char";
    case ScalarType::UInt8: return "uchar";
    case ScalarType::Int16: return "short";
    case ScalarType::UInt16: return "ushort";
    case ScalarType::Int32: return "int";
    case ScalarType::UInt32: return "uint";
    case ScalarType::Float32: return "float";
    case ScalarType::Float64: return "double";
  }
  return "float";
}

void PointCloud::set_scalar(const std::string& name, const std::vector<float>& values, ScalarType type) {
  set_scalar(name, std::vector<double>(values.begin(), values.end()), type);
}

void PointCloud::set_scalar(const std::string& name, std::vector<double> values, ScalarType type) {
  if (values.size() != points.size())
    throw Error("scalar field '" + name + "' has " + std::to_string(values.size()) + " values for " +
                std::to_string(points.size()) + " points");
  for (auto& field : scalars)
    if (field.name == name) {
      field.values = std::move(values);
      field.type = type;
      return;
    }
  scalars.push_back({name, std::move(values), type});
}

}  // namespace dfnf
