#include "metrics/scan_reference.h"

#include <catch2/catch.hpp>

#include "baselines/normal_baselines.h"
#include "core/error.h"
#include "ground_truth/sample_mesh.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("a scan's own reference measures offsets along its normals, in units of its spacing", "[metrics]") {
  // A sphere scan with PCA normals: a point pushed out by h along the radius is h off the
  // surface, to the flatness of the tangent plane over one spacing.
  const SurfaceSamples samples = sample_mesh_by_area(test::make_icosphere(4), {5000, 3});
  PcaNormalParams pca;
  pca.k = 20;
  const ScanReference reference(samples.points, pca_normals(samples.points, pca, 1));
  REQUIRE(reference.spacing() > 0);
  CHECK(reference.rms_distance(samples.points, 1) == Approx(0).margin(1e-12));  // the clean scan itself
  const double h = 0.5 * reference.spacing();
  Points pushed = samples.points;
  for (Vec3& p : pushed) p += h * p.normalized();
  const std::vector<double> d = reference.distances(pushed, 2);
  REQUIRE(d.size() == pushed.size());
  size_t near_h = 0;
  for (double x : d) near_h += std::abs(x - h) < 0.1 * h;
  CHECK(near_h > 0.95 * d.size());
  CHECK(reference.rms_distance(pushed, 1) / reference.spacing() == Approx(0.5).epsilon(0.05));
}

TEST_CASE("a scan reference rejects mismatched or tiny input", "[metrics][errors]") {
  const Points three{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  CHECK_THROWS_WITH(ScanReference(three, Normals(2, Vec3::UnitZ())), Contains("3 points but 2 normals"));
  CHECK_THROWS_WITH(ScanReference(three, Normals(3, Vec3::UnitZ())), Contains("at least 7"));
}
