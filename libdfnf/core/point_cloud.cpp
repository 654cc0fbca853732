#include "core/point_cloud.h"

#include "core/error.h"

namespace dfnf {

const ScalarField* PointCloud::find_scalar(const std::string& name) const {
  for (const auto& field : scalars)
    if (field.name == name) return &field;
  return nullptr;
}

void PointCloud::set_scalar(const std::string& name, std::vector<float> values) {
  if (values.size() != points.size())
    throw Error("scalar field '" + name + "' has " + std::to_string(values.size()) + " values for " +
                std::to_string(points.size()) + " points");
  for (auto& field : scalars)
    if (field.name == name) {
      field.values = std::move(values);
      return;
    }
  scalars.push_back({name, std::move(values)});
}

}  // namespace dfnf
