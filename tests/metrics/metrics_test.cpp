#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <limits>

#include "core/error.h"
#include "data/manifest.h"
#include "fixtures.h"
#include "ground_truth/sample_mesh.h"
#include "metrics/evaluate_result.h"
#include "metrics/normal_error.h"
#include "metrics/surface_distance.h"

using namespace dfnf;
using Catch::Matchers::Contains;

TEST_CASE("identical clouds and normals score zero", "[metrics]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_cube(), {3000, 1});
  const NormalError e = summarize_normal_error(normal_angles(s.normals, s.normals));
  CHECK(e.msae == 0);
  CHECK(e.pgp5 == 1.0);
  CHECK(chamfer_e5(s.points, s.points, 2 * std::sqrt(3.0)) == 0);
  const std::vector<double> d = distances_to_mesh(s.points, test::make_cube());
  CHECK(rmse_per_mille(d, 2 * std::sqrt(3.0)) < 1e-9);
}

TEST_CASE("a known rotation gives a known angle, orientation does not matter", "[metrics]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_icosphere(2), {1000, 2});
  const double theta = 7.0 * M_PI / 180;
  Normals turned(s.normals.size());
  for (size_t i = 0; i < turned.size(); ++i) {
    const Vec3 axis = s.normals[i].unitOrthogonal();  // rotate each normal by θ about an axis ⟂ to it
    turned[i] = (i % 2 ? -1.0 : 1.0) * (Eigen::AngleAxisd(theta, axis) * s.normals[i]);
  }
  const NormalError e = summarize_normal_error(normal_angles(turned, s.normals));
  CHECK(e.msae == Approx(theta * theta));
  CHECK(e.rms_angle_deg == Approx(7.0));
  CHECK(e.pgp5 == 0.0);
  CHECK(e.pgp10 == 1.0);
  REQUIRE_THROWS_AS(normal_angles(turned, Normals(3)), Error);
}

TEST_CASE("distances to a mesh and the Chamfer distance on hand-made offsets", "[metrics]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_cube(), {2000, 3});
  Points lifted = s.points;
  for (size_t i = 0; i < lifted.size(); ++i) lifted[i] += 0.01 * s.normals[i];  // 0.01 outside every face
  const std::vector<double> d = distances_to_mesh(lifted, test::make_cube());
  for (double v : d) CHECK(v == Approx(0.01).margin(1e-9));
  const double D = 2 * std::sqrt(3.0);
  CHECK(rmse_per_mille(d, D) == Approx(0.01 / D * 1e3));
  // One point of b shifted by δ: only its own nearest-neighbour terms change.
  Points shifted = s.points;
  shifted[0] += Vec3(0, 0, 1e-4);
  CHECK(chamfer_e5(s.points, shifted, 1.0) > 0);
  CHECK(chamfer_e5(s.points, shifted, 1.0) <= 2 * 1e-8 / 2000 * 1e5 + 1e-12);
}

TEST_CASE("the nearest triangle's normal is the face normal, lifted points included", "[metrics]") {
  const SurfaceSamples s = sample_mesh_by_area(test::make_cube(), {2000, 4});
  Points lifted = s.points;
  for (size_t i = 0; i < lifted.size(); ++i) lifted[i] += (i % 2 ? 0.02 : -0.02) * s.normals[i];  // either side of the face
  const Normals exact = nearest_face_normals(lifted, test::make_cube());
  REQUIRE(exact.size() == lifted.size());
  size_t agree = 0;
  for (size_t i = 0; i < exact.size(); ++i) {
    CHECK(exact[i].norm() == Approx(1.0));
    agree += std::abs(exact[i].dot(s.normals[i])) > 1 - 1e-9;
  }
  // Inside the cube a point within 0.02 of an edge is nearer the other face; few points are.
  CHECK(agree > 0.97 * exact.size());
  CHECK(agree < exact.size());
}

TEST_CASE("dfnf-eval refuses a result of another mesh or with another point count", "[metrics][errors]") {
  test::TempDir dir;
  const std::string manifest = test::build_tiny_dataset(dir.file("ds"), 1500);
  const std::vector<ManifestEntry> entries = read_manifest(manifest);
  REQUIRE(entries.size() == 2);
  const ManifestEntry& tetrahedron = entries[0].mesh == "tetrahedron" ? entries[0] : entries[1];
  const ManifestEntry& knob = entries[0].mesh == "tetrahedron" ? entries[1] : entries[0];
  const std::string meshes = std::filesystem::path(test::real_mesh_path("tetrahedron")).parent_path().string();
  const ResultScorer scorer(tetrahedron, dir.file("ds"), meshes);
  // The noisy cloud itself is a result of this mesh (what --positions-only scores).
  CHECK_NOTHROW(scorer.check_result_matches(scorer.noisy(), "noisy.ply"));
  const ResultScorer knob_scorer(knob, dir.file("ds"), meshes);
  REQUIRE(knob_scorer.noisy().size() == scorer.noisy().size());
  REQUIRE_THROWS_WITH(scorer.check_result_matches(knob_scorer.noisy(), "knob.ply"),
                      Contains("knob.ply") && Contains("tetrahedron") && Contains("not a result of this mesh"));
  Points fewer = scorer.noisy();
  fewer.pop_back();
  REQUIRE_THROWS_WITH(scorer.check_result_matches(fewer, "fewer.ply"), Contains("fewer.ply") && Contains("1499 points"));
}

TEST_CASE("a report's JSON parses back, with names escaped and NaN as null", "[metrics]") {
  EvaluationReport r;
  r.mesh = "odd \"name\"\\ here";
  r.level = 0.01;
  r.points = 20000;
  r.rmse_e3 = std::numeric_limits<double>::quiet_NaN();
  r.chamfer_e5 = 1.2345678;
  r.has_normals = true;
  r.surface.msae = 0.11200000000000001;
  r.has_labels = true;
  r.recall = 0.5;
  const nlohmann::json json = nlohmann::json::parse(report_json(r, "dfnf"));
  CHECK(json["method"] == "dfnf");
  CHECK(json["mesh"] == r.mesh);
  CHECK(json["points"] == 20000);
  CHECK(json["rmse_e3"].is_null());
  CHECK(json["chamfer_e5"].get<double>() == 1.23457);  // six significant digits
  CHECK(json["normals_surface_gt"]["msae"].get<double>() == 0.112);
  CHECK(json["recall"].get<double>() == 0.5);
}
