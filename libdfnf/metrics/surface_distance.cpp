// CGAL's AABB tree (geometry/triangle_tree.h) costs about 30 s and 1.6 GB to compile here.
#include "metrics/surface_distance.h"

#include <cmath>

#include "core/error.h"
#include "core/threads.h"
#include "geometry/kd_tree.h"
#include "geometry/triangle_tree.h"

namespace dfnf {

namespace {
using Kernel = TriangleTree::Kernel;

// Mean over `from` of the squared distance to the nearest point of `to`.
double mean_nearest_squared(const Points& from, const Points& to, int threads) {
  const KdTree tree(to);
  std::vector<double> d2(from.size());
  const long n = static_cast<long>(from.size());
#pragma omp parallel for schedule(static) num_threads(resolve_threads(threads))
  for (long i = 0; i < n; ++i) tree.nearest(from[i], &d2[i]);
  double sum = 0;
  for (double v : d2) sum += v;
  return sum / static_cast<double>(from.size());
}

Kernel::Point_3 to_cgal(const Vec3& p) { return TriangleTree::point(p); }

}  // namespace

std::vector<double> distances_to_mesh(const Points& points, const TriangleMesh& mesh, int threads) {
  const TriangleTree triangles(mesh, "distance to mesh", /*distance_queries=*/true);
  std::vector<double> distances(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 256) num_threads(resolve_threads(threads))
  for (long i = 0; i < n; ++i) distances[i] = std::sqrt(triangles.tree().squared_distance(to_cgal(points[i])));
  return distances;
}

Normals nearest_face_normals(const Points& points, const TriangleMesh& mesh, int threads) {
  const TriangleTree triangles(mesh, "distance to mesh", /*distance_queries=*/true);
  Normals normals(points.size());
  const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(dynamic, 256) num_threads(resolve_threads(threads))
  for (long i = 0; i < n; ++i) {
    const Kernel::Triangle_3& t = *triangles.tree().closest_point_and_primitive(to_cgal(points[i])).second;
    const Kernel::Vector_3 normal = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    normals[i] = Vec3(normal.x(), normal.y(), normal.z()).normalized();
  }
  return normals;
}

double rmse_per_mille(const std::vector<double>& distances, double diagonal) {
  if (distances.empty() || !(diagonal > 0)) throw Error("RMSE: needs points and a positive diagonal");
  double sum2 = 0;
  for (double d : distances) sum2 += d * d;
  return std::sqrt(sum2 / distances.size()) / diagonal * 1e3;
}

double chamfer_e5(const Points& a, const Points& b, double diagonal, int threads) {
  if (a.empty() || b.empty() || !(diagonal > 0)) throw Error("Chamfer distance: needs two non-empty clouds and a positive diagonal");
  return (mean_nearest_squared(a, b, threads) + mean_nearest_squared(b, a, threads)) / (diagonal * diagonal) * 1e5;
}

}  // namespace dfnf
