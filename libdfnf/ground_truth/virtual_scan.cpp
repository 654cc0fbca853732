#include "ground_truth/virtual_scan.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "geometry/triangle_tree.h"
#include "ground_truth/sample_mesh.h"
#include "noise/gaussian_noise.h"

namespace dfnf {

namespace {

// `count` unit directions spread evenly over the sphere (a Fibonacci lattice).
Points sphere_directions(int count) {
  Points out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = count == 1 ? 1.0 : 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return out;
}
}  // namespace

VirtualScan virtual_scan(const TriangleMesh& mesh, const VirtualScanParams& params) {
  if (params.samples == 0 || params.viewpoints < 1) throw Error("virtual scan: samples and viewpoints must be at least 1");
  if (!(params.distance > 0.5)) throw Error("virtual scan: distance must exceed 0.5 diagonals (outside the box)");
  if (!(params.max_incidence_deg > 0 && params.max_incidence_deg < 90))
    throw Error("virtual scan: max_incidence_deg must lie in (0, 90)");
  if (!(params.range_noise >= 0) || !(params.hit_tolerance > 0))
    throw Error("virtual scan: range_noise must be 0 or more and hit_tolerance above 0");
  const SurfaceSamples samples = sample_mesh_by_area(mesh, {params.samples, params.seed});
  Vec3 low = mesh.vertices.front(), high = low;
  for (const Vec3& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  const double diagonal = (high - low).norm();
  const Vec3 centre = (low + high) / 2;

  const TriangleTree triangles(mesh, "virtual scan", /*distance_queries=*/false);

  VirtualScan scan;
  for (const Vec3& d : sphere_directions(params.viewpoints)) scan.viewpoints.push_back(centre + params.distance * diagonal * d);
  const double cos_max = std::cos(params.max_incidence_deg * M_PI / 180);
  const double tolerance = params.hit_tolerance * diagonal;
  for (size_t i = 0; i < samples.points.size(); ++i) {
    const Vec3& s = samples.points[i];
    const Vec3& n = samples.normals[i];
    for (size_t v = 0; v < scan.viewpoints.size(); ++v) {
      const Vec3 sight = s - scan.viewpoints[v];
      const double length = sight.norm();
      // Facing the scanner (normals may point either way on an unoriented mesh: |cos|).
      if (std::abs(n.dot(sight)) < cos_max * length) continue;
      const TriangleTree::Kernel::Ray_3 ray(TriangleTree::point(scan.viewpoints[v]), TriangleTree::point(s));
      const auto hit = triangles.tree().first_intersection(ray);
      if (!hit) continue;
      const int face = triangles.face_of(hit->second);
      const auto* at = boost::get<TriangleTree::Kernel::Point_3>(&hit->first);
      const bool reaches = face == samples.faces[i] ||
                           (at && (Vec3(at->x(), at->y(), at->z()) - s).norm() <= tolerance);
      if (!reaches) continue;
      scan.clean.push_back(s);
      scan.sight.push_back(sight / length);
      scan.normals.push_back(n);
      scan.faces.push_back(samples.faces[i]);
      scan.viewpoint.push_back(static_cast<int>(v));
      break;
    }
  }
  if (scan.clean.empty())
    throw Error("virtual scan: no sample is seen from the " + std::to_string(params.viewpoints) + " viewpoints");
  scan.noisy = add_range_noise(scan.clean, scan.sight, params.range_noise * diagonal, params.seed ^ 0x9e3779b97f4a7c15ULL);
  return scan;
}

}  // namespace dfnf
