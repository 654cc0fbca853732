#include "data/labeled_cloud_io.h"

#include "core/error.h"
#include "io/point_cloud_io.h"

namespace dfnf {

namespace {
const char* const kNormalNames[6] = {"n1x", "n1y", "n1z", "n2x", "n2y", "n2z"};

template <class T>
std::vector<float> to_float(const std::vector<T>& values) {
  return std::vector<float>(values.begin(), values.end());
}
}  // namespace

PointCloud labeled_cloud_to_ply(const Points& noisy, const PointLabels& labels) {
  PointCloud cloud;
  cloud.points = noisy;
  cloud.normals = labels.normal;
  cloud.set_scalar("label", to_float(labels.feature), ScalarType::UInt8);
  cloud.set_scalar("balance", to_float(labels.balance), ScalarType::UInt8);
  cloud.set_scalar("theta", labels.theta);
  cloud.set_scalar("weight", labels.weight);
  cloud.set_scalar("w1", labels.w1);
  cloud.set_scalar("w2", labels.w2);
  for (int k = 0; k < 6; ++k) {
    const Normals& source = k < 3 ? labels.n1 : labels.n2;
    std::vector<float> values(noisy.size());
    for (size_t i = 0; i < noisy.size(); ++i) values[i] = static_cast<float>(source[i][k % 3]);
    cloud.set_scalar(kNormalNames[k], std::move(values));
  }
  cloud.set_scalar("nearest", std::vector<double>(labels.nearest_clean.begin(), labels.nearest_clean.end()),
                   ScalarType::UInt32);
  return cloud;
}

void read_labeled_cloud(const std::string& path, Points& noisy, PointLabels& labels) {
  PointCloud cloud = read_point_cloud(path);
  if (!cloud.has_normals()) throw Error(path + ": not a dfnf labeled cloud: no nx, ny, nz properties");
  auto values_of = [&](const char* name) -> const std::vector<double>& {
    const ScalarField* f = cloud.find_scalar(name);
    if (!f) throw Error(path + ": not a dfnf labeled cloud: property '" + name + "' is missing");
    return f->values;
  };
  auto field = [&](const char* name) { return to_float(values_of(name)); };
  const size_t n = cloud.size();
  labels = PointLabels();
  for (float v : field("label")) labels.feature.push_back(v > 0.5f);
  for (float v : field("balance")) labels.balance.push_back(v > 0.5f);
  labels.theta = field("theta");
  labels.weight = field("weight");
  labels.w1 = field("w1");
  labels.w2 = field("w2");
  labels.n1.resize(n);
  labels.n2.resize(n);
  for (int k = 0; k < 6; ++k) {
    const std::vector<float> values = field(kNormalNames[k]);
    Normals& target = k < 3 ? labels.n1 : labels.n2;
    for (size_t i = 0; i < n; ++i) target[i][k % 3] = values[i];
  }
  for (double v : values_of("nearest")) labels.nearest_clean.push_back(static_cast<uint32_t>(v));
  labels.normal = std::move(cloud.normals);
  noisy = std::move(cloud.points);
}

}  // namespace dfnf
