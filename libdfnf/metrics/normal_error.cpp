#include "metrics/normal_error.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace dfnf {

double normal_angle(const Vec3& a, const Vec3& b) {
  const double la = a.norm(), lb = b.norm();
  const double c = la > 0 && lb > 0 ? std::abs(a.dot(b)) / (la * lb) : 0.0;
  return std::acos(std::clamp(c, 0.0, 1.0));
}

std::vector<double> normal_angles(const Normals& estimated, const Normals& truth) {
  if (estimated.size() != truth.size())
    throw Error("normal error: " + std::to_string(estimated.size()) + " estimated normals for " +
                std::to_string(truth.size()) + " reference normals");
  std::vector<double> angles(estimated.size());
  for (size_t i = 0; i < angles.size(); ++i) angles[i] = normal_angle(estimated[i], truth[i]);
  return angles;
}

NormalError summarize_normal_error(const std::vector<double>& angles, const std::vector<uint8_t>* mask) {
  NormalError e;
  constexpr double kDeg = M_PI / 180.0;
  double sum2 = 0;
  size_t good5 = 0, good10 = 0;
  for (size_t i = 0; i < angles.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    sum2 += angles[i] * angles[i];
    good5 += angles[i] < 5 * kDeg;
    good10 += angles[i] < 10 * kDeg;
    ++e.count;
  }
  if (e.count == 0) return e;
  e.msae = sum2 / e.count;
  e.rms_angle_deg = std::sqrt(e.msae) / kDeg;
  e.pgp5 = static_cast<double>(good5) / e.count;
  e.pgp10 = static_cast<double>(good10) / e.count;
  return e;
}

}  // namespace dfnf
