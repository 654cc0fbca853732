#include "ground_truth/point_labels.h"

#include <catch2/catch.hpp>

#include "data/labeled_cloud.h"
#include "fixtures.h"

using namespace dfnf;

namespace {
GroundTruthParams unrotated() {
  GroundTruthParams params;
  params.rotate = false;
  params.sampling.num_points = 20000;
  return params;
}
}  // namespace

TEST_CASE("g(theta) at 0, 30 and 90 degrees", "[ground_truth]") {
  CHECK(classifier_weight(0.0) == Approx(std::exp(-1.0 / 3.0)));
  CHECK(classifier_weight(M_PI / 6) == Approx(1.0));
  CHECK(classifier_weight(M_PI / 2) == Approx(std::exp(1.0)));
}

TEST_CASE("a plane and a sphere have no feature points", "[ground_truth]") {
  for (const TriangleMesh& mesh : {test::make_square(), test::make_icosphere(3)}) {
    const MeshGroundTruth truth = prepare_mesh_ground_truth("shape", mesh, 1, unrotated());
    const LabeledCloud cloud = make_labeled_cloud(truth, 0.01, 2, unrotated());
    size_t features = 0;
    for (uint8_t f : cloud.labels.feature) features += f;
    CHECK(features == 0);
    CHECK(cloud.sharp_points == 0);
  }
}

TEST_CASE("a cube's feature band has width 2 r_avg along every edge", "[ground_truth]") {
  const MeshGroundTruth truth = prepare_mesh_ground_truth("cube", test::make_cube(), 1, unrotated());
  const LabeledCloud cloud = make_labeled_cloud(truth, 0.0, 2, unrotated());  // noise-free
  const double band = 2 * cloud.r_avg;
  size_t features = 0, mismatched = 0;
  for (size_t i = 0; i < cloud.noisy.size(); ++i) {
    features += cloud.labels.feature[i];
    // Distance to the nearest edge, within the point's own face: the second-largest |coordinate|.
    Vec3 a = cloud.noisy[i].cwiseAbs();
    std::sort(a.data(), a.data() + 3);
    const double to_edge = 1.0 - a[1];
    // Ψ is sampled at ≤ r_avg/2, so the band's border is exact to r_avg/4 along the edge.
    if (to_edge < band - 0.05 * band) mismatched += !cloud.labels.feature[i];
    if (to_edge > band + 1e-9) mismatched += cloud.labels.feature[i];
  }
  CHECK(mismatched == 0);
  const double side = 2.0, expected_fraction = 1.0 - std::pow((side - 2 * band) / side, 2);
  CHECK(static_cast<double>(features) / cloud.noisy.size() == Approx(expected_fraction).epsilon(0.05));
}

TEST_CASE("n1 and n2 of a cube edge point are its two face normals, dominant first", "[ground_truth]") {
  const MeshGroundTruth truth = prepare_mesh_ground_truth("cube", test::make_cube(), 1, unrotated());
  const LabeledCloud cloud = make_labeled_cloud(truth, 0.0, 2, unrotated());
  const PointLabels& l = cloud.labels;
  size_t checked = 0, dominant_checked = 0, dominant_right = 0;
  for (size_t i = 0; i < cloud.noisy.size(); ++i) {
    const Vec3& p = cloud.noisy[i];
    // Points near the middle of the edge x = 1, y = 1.
    if (!(p.x() > 0.99 || p.y() > 0.99) || std::abs(p.z()) > 0.8 || !l.feature[i]) continue;
    if (1 - std::min(p.x(), p.y()) > 2 * cloud.r_avg) continue;
    const bool pair = (l.n1[i] - Vec3::UnitX()).norm() < 1e-9 ? (l.n2[i] - Vec3::UnitY()).norm() < 1e-9
                                                               : (l.n1[i] - Vec3::UnitY()).norm() < 1e-9 &&
                                                                     (l.n2[i] - Vec3::UnitX()).norm() < 1e-9;
    CHECK(pair);
    CHECK(l.theta[i] == Approx(M_PI / 2));
    CHECK(l.weight[i] == Approx(std::exp(1.0)));
    CHECK(l.w1[i] >= l.w2[i]);
    ++checked;
    // Far enough from the crease, the dominant normal is that of the face the point lies on.
    if (1 - std::min(p.x(), p.y()) > 1.5 * cloud.r_avg) {
      const Vec3 own = p.x() > 0.999999 ? Vec3::UnitX() : Vec3::UnitY();
      dominant_right += (l.n1[i] - own).norm() < 1e-9 && !l.balance[i];
      ++dominant_checked;
    }
  }
  CHECK(checked > 50);
  REQUIRE(dominant_checked > 20);
  CHECK(dominant_right >= 0.95 * dominant_checked);
}

TEST_CASE("non-feature labels take the nearest clean sample's normal", "[ground_truth]") {
  const MeshGroundTruth truth = prepare_mesh_ground_truth("sphere", test::make_icosphere(3), 1, unrotated());
  const LabeledCloud cloud = make_labeled_cloud(truth, 0.01, 2, unrotated());
  for (size_t i = 0; i < cloud.noisy.size(); i += 97) {
    CHECK(cloud.labels.normal[i] == truth.clean.normals[cloud.labels.nearest_clean[i]]);
    CHECK(cloud.labels.normal[i].dot(cloud.noisy[i].normalized()) > 0.95);  // roughly radial
  }
}

TEST_CASE("labels on a wedge of known angle: the apex edge's two faces and their angle", "[ground_truth]") {
  for (double apex : {40.0, 110.0}) {
    INFO("apex angle " << apex);
    const TriangleMesh wedge = test::make_wedge(apex);
    const MeshGroundTruth truth = prepare_mesh_ground_truth("wedge", wedge, 1, unrotated());
    const LabeledCloud cloud = make_labeled_cloud(truth, 0.005, 2, unrotated());
    const double h = apex * M_PI / 360.0;
    const Vec3 upper(-std::sin(h), std::cos(h), 0), lower(-std::sin(h), -std::cos(h), 0);  // the apex faces' normals
    const double expected = std::acos(std::abs(upper.dot(lower)));
    size_t near_apex = 0, labeled = 0;
    for (size_t i = 0; i < cloud.noisy.size(); ++i) {
      const Vec3& p = cloud.noisy[i];
      // Near the apex edge, away from the caps and the far side's edges.
      if (p.head<2>().norm() > cloud.r_avg || std::abs(p.z()) > 0.3) continue;
      ++near_apex;
      if (!cloud.labels.feature[i]) continue;
      ++labeled;
      CHECK(cloud.labels.theta[i] == Approx(expected).margin(1e-6));
      const Vec3& a = cloud.labels.n1[i];
      const Vec3& b = cloud.labels.n2[i];
      const bool pair = (std::abs(a.dot(upper)) > 1 - 1e-9 && std::abs(b.dot(lower)) > 1 - 1e-9) ||
                        (std::abs(a.dot(lower)) > 1 - 1e-9 && std::abs(b.dot(upper)) > 1 - 1e-9);
      CHECK(pair);
    }
    REQUIRE(near_apex > 20);
    CHECK(labeled == near_apex);  // every point within r_avg of the crease is a feature point
  }
  // A 160° wedge's apex faces differ by 20°, under the 36° of a sharp edge: no feature there.
  const MeshGroundTruth flat = prepare_mesh_ground_truth("wedge", test::make_wedge(160.0), 1, unrotated());
  const LabeledCloud cloud = make_labeled_cloud(flat, 0.005, 2, unrotated());
  for (size_t i = 0; i < cloud.noisy.size(); ++i)
    if (cloud.noisy[i].head<2>().norm() < 0.05 && std::abs(cloud.noisy[i].z()) < 0.3) CHECK_FALSE(cloud.labels.feature[i]);
}

TEST_CASE("near a cube corner the across rule pairs the own face with one across a crease", "[ground_truth]") {
  GroundTruthParams params = unrotated();
  const MeshGroundTruth truth = prepare_mesh_ground_truth("cube", test::make_cube(), 1, params);
  size_t own_left_out[2] = {0, 0}, near_corner = 0;
  for (PairRule rule : {PairRule::Across, PairRule::Widest}) {
    params.labels.pair_rule = rule;
    const LabeledCloud cloud = make_labeled_cloud(truth, 0.0, 2, params);
    const PointLabels& l = cloud.labels;
    near_corner = 0;
    for (size_t i = 0; i < cloud.noisy.size(); ++i) {
      const Vec3 q = cloud.noisy[i].cwiseAbs();
      // On some face, within 2 r_avg of the two edges through one of its corners.
      if ((Vec3::Ones() - q).maxCoeff() > 2 * cloud.r_avg || !l.feature[i]) continue;
      ++near_corner;
      const Vec3& own = l.normal[i];
      const bool own_in_pair = std::abs(l.n1[i].dot(own)) > 1 - 1e-9 || std::abs(l.n2[i].dot(own)) > 1 - 1e-9;
      own_left_out[rule == PairRule::Widest] += !own_in_pair;
      if (rule == PairRule::Across) {
        CHECK(own_in_pair);
        CHECK(l.theta[i] == Approx(M_PI / 2));  // the other member is one of the two faces across
      }
    }
  }
  REQUIRE(near_corner > 20);
  CHECK(own_left_out[0] == 0);
  // The widest pair of a corner's patch is any two of its three faces: often not the own one.
  CHECK(own_left_out[1] > near_corner / 10);
}

TEST_CASE("pair rules parse by name", "[ground_truth]") {
  CHECK(parse_pair_rule("across", "k") == PairRule::Across);
  CHECK(parse_pair_rule("widest", "k") == PairRule::Widest);
  CHECK(pair_rule_name(PairRule::Widest) == "widest");
  CHECK_THROWS_WITH(parse_pair_rule("wide", "file.yaml:3 ground_truth.pair_rule"),
                    Catch::Contains("file.yaml:3") && Catch::Contains("across or widest"));
}
