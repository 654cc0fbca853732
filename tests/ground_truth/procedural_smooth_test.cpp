#include "ground_truth/procedural_smooth.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/error.h"
#include "data/labeled_cloud.h"
#include "ground_truth/solid_mesh.h"

using namespace dfnf;

namespace {

constexpr int kSeeds = 3;

const std::vector<ProceduralSmooth>& sample_shapes() {
  static const std::vector<ProceduralSmooth> shapes = [] {
    std::vector<ProceduralSmooth> out;
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) out.push_back(make_procedural_smooth(seed));
    return out;
  }();
  return shapes;
}

}  // namespace

TEST_CASE("procedural smooth shapes are closed unit-diagonal solids without creases", "[ground_truth][procedural]") {
  for (const ProceduralSmooth& shape : sample_shapes()) {
    INFO(shape.description);
    const TriangleMesh& m = shape.mesh;
    CHECK(m.faces.size() > 5000);
    CHECK(find_solid_defect(m, 1e-7).empty());
    CHECK(bounding_box_diagonal(m.vertices) == Approx(1.0).epsilon(1e-9));
    CHECK(signed_volume(m) > 0);
    CHECK(shape.max_dihedral_deg <= 30.0);
    CHECK(max_dihedral_turn_deg(m) == shape.max_dihedral_deg);
    CHECK(shape.description.find("limb") != std::string::npos);
  }
}

TEST_CASE("procedural smooth: a seed gives one mesh, seeds give different meshes", "[ground_truth][procedural]") {
  const ProceduralSmooth again = make_procedural_smooth(1);
  CHECK(again.mesh.vertices == sample_shapes()[0].mesh.vertices);
  CHECK(again.mesh.faces == sample_shapes()[0].mesh.faces);
  CHECK(sample_shapes()[0].mesh.vertices.size() != sample_shapes()[1].mesh.vertices.size());
}

TEST_CASE("procedural smooth shapes' thin parts are no feature points", "[ground_truth][procedural]") {
  // The ground truth of the dataset builder, at 1 % noise: every dihedral angle is small, so the
  // sharp set, and with it the feature share, is empty, however thin the limbs are.
  GroundTruthParams params;
  params.threads = 2;
  for (int k = 0; k < 2; ++k) {
    const MeshGroundTruth truth = prepare_mesh_ground_truth("smooth", sample_shapes()[k].mesh, 7, params);
    const LabeledCloud cloud = make_labeled_cloud(truth, 0.01, 11, params);
    size_t features = 0;
    for (size_t i = 0; i < cloud.labels.size(); ++i) features += cloud.labels.feature[i];
    CHECK(cloud.sharp_points == 0);
    CHECK(features == 0);
  }
  // The same rule does mark a box's edges: the test above is not blind.
  TriangleMesh box;
  box.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  box.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
               {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  const MeshGroundTruth truth = prepare_mesh_ground_truth("box", box, 7, params);
  CHECK(make_labeled_cloud(truth, 0.01, 11, params).sharp_points > 100);
}

TEST_CASE("procedural smooth rejects parameters out of range", "[ground_truth][procedural]") {
  const auto rejects = [](auto change, const std::string& key) {
    ProceduralSmoothParams p;
    change(p);
    CHECK_THROWS_WITH(make_procedural_smooth(1, p), Catch::Contains(key));
  };
  rejects([](ProceduralSmoothParams& p) { p.max_limbs = p.min_limbs - 1; }, "max_limbs");
  rejects([](ProceduralSmoothParams& p) { p.min_thickness = 0; }, "min_thickness");
  rejects([](ProceduralSmoothParams& p) { p.facet_distance = -1; }, "facet_distance");
  rejects([](ProceduralSmoothParams& p) { p.max_dihedral_deg = 90; }, "max_dihedral_deg");
  rejects([](ProceduralSmoothParams& p) { p.max_attempts = 0; }, "max_attempts");
}

TEST_CASE("procedural smooth throws when no draw can meet the contract", "[ground_truth][procedural]") {
  ProceduralSmoothParams p;
  p.max_dihedral_deg = 0.5;  // no mesh of curved parts is this fine
  p.max_attempts = 2;
  CHECK_THROWS_AS(make_procedural_smooth(1, p), Error);
}
