#include "geometry/flat_patches.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"

namespace dfnf {

double plane_thickness(const Points& cloud, const std::vector<Neighbor>& neighbors, Vec3* normal) {
  if (normal) *normal = Vec3::Zero();
  if (neighbors.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  Vec3 centroid = Vec3::Zero();
  for (const Neighbor& nb : neighbors) centroid += cloud[nb.first];
  centroid /= static_cast<double>(neighbors.size());
  Mat3 covariance = Mat3::Zero();
  for (const Neighbor& nb : neighbors) {
    const Vec3 d = cloud[nb.first] - centroid;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(neighbors.size());
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(covariance);
  if (normal) *normal = solver.eigenvectors().col(0);  // eigenvalues ascending
  return std::sqrt(std::max(0.0, solver.eigenvalues()[0]));
}

double median_thickness(std::vector<double> thickness) {
  thickness.erase(std::remove_if(thickness.begin(), thickness.end(), [](double v) { return std::isnan(v); }),
                  thickness.end());
  if (thickness.empty()) return 0;
  const auto middle = thickness.begin() + static_cast<std::ptrdiff_t>(thickness.size() / 2);
  std::nth_element(thickness.begin(), middle, thickness.end());
  return *middle;
}

void patch_thickness(const Points& cloud, const KdTree& tree, double radius, int min_points,
                     const std::vector<size_t>* rows, int threads, std::vector<double>& thickness, Normals& normals) {
  if (!(radius > 0)) throw Error("flat patches: the patch radius must be positive");
  thickness.resize(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  normals.resize(cloud.size(), Vec3::Zero());
  const size_t fewest = static_cast<size_t>(std::max(min_points, 3));
  const long n = static_cast<long>(rows ? rows->size() : cloud.size());
#pragma omp parallel num_threads(resolve_threads(threads))
  {
    std::vector<Neighbor> patch;
#pragma omp for schedule(dynamic, 256)
    for (long r = 0; r < n; ++r) {
      const size_t i = rows ? (*rows)[static_cast<size_t>(r)] : static_cast<size_t>(r);
      tree.radius_search(cloud[i], radius, patch);
      if (patch.size() < fewest) {
        thickness[i] = std::numeric_limits<double>::quiet_NaN();
        normals[i] = Vec3::Zero();
      } else {
        thickness[i] = plane_thickness(cloud, patch, &normals[i]);
      }
    }
  }
}

}  // namespace dfnf
