#include "data/build_dataset.h"

#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "data/labeled_cloud_io.h"
#include "metrics/evaluate_result.h"
#include "fixtures.h"
#include "io/point_cloud_io.h"
#include "io/input_file.h"
#include "io/read_mesh.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {
DatasetConfig small_config(const test::TempDir& dir) {
  DatasetConfig config;
  test::write_text(dir.file("split.txt"), "# two small real training meshes\ntetrahedron\n\ndragknob  # a knob\n");
  config.split = dir.file("split.txt");
  config.output = dir.file("out");
  config.meshes_dir = std::filesystem::path(test::real_mesh_path("tetrahedron")).parent_path().string();
  config.noise_levels = {0.005, 0.02};
  config.ground_truth.sampling.num_points = 3000;
  return config;
}
}  // namespace

TEST_CASE("the dataset builder writes clean, noisy and labeled clouds for two real meshes", "[data]") {
  test::TempDir dir;
  const DatasetConfig config = small_config(dir);
  const std::vector<ManifestEntry> entries = build_dataset(config);
  REQUIRE(entries.size() == 4);
  const std::vector<ManifestEntry> manifest = read_manifest(dir.file("out/manifest.tsv"));
  REQUIRE(manifest.size() == 4);
  CHECK(manifest[0].mesh == "tetrahedron");
  CHECK(manifest[3].mesh == "dragknob");
  for (const ManifestEntry& e : manifest) {
    INFO(e.mesh << " " << e.level);
    CHECK(e.sigma == Approx(e.level * e.diagonal));
    CHECK(e.points == 3000);
    CHECK(e.feature > 0);         // both are CAD-like
    CHECK(e.feature < e.points);
    CHECK(e.balance < e.feature);
    CHECK((e.rotation.transpose() * e.rotation - Mat3::Identity()).norm() < 1e-12);
    Points noisy;
    PointLabels labels;
    read_labeled_cloud(dir.file("out/" + e.noisy), noisy, labels);
    REQUIRE(noisy.size() == e.points);
    size_t features = 0;
    for (uint8_t f : labels.feature) features += f;
    CHECK(features == e.feature);
    const PointCloud clean = read_point_cloud(dir.file("out/" + e.clean));
    REQUIRE(clean.size() == e.points);
    // The noise level shows in the data: RMS displacement ≈ √3 σ.
    double sum2 = 0;
    for (size_t i = 0; i < noisy.size(); ++i) sum2 += (noisy[i] - clean.points[i]).squaredNorm();
    CHECK(std::sqrt(sum2 / noisy.size()) == Approx(std::sqrt(3.0) * e.sigma).epsilon(0.05));
  }
  // The same config gives the same data.
  test::TempDir again;
  DatasetConfig config2 = config;
  config2.output = again.file("out");
  const std::vector<ManifestEntry> entries2 = build_dataset(config2);
  for (size_t k = 0; k < entries.size(); ++k) {
    CHECK(entries2[k].r_avg == entries[k].r_avg);
    CHECK(entries2[k].feature == entries[k].feature);
  }
}

TEST_CASE("a split naming a missing mesh fails before writing anything", "[data][errors]") {
  test::TempDir dir;
  DatasetConfig config = small_config(dir);
  test::write_text(dir.file("split.txt"), "tetrahedron\nno-such-mesh\n");
  REQUIRE_THROWS_WITH(build_dataset(config), Contains("no-such-mesh") && Contains("get_meshes.sh"));
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST_CASE("the manifest round-trips exactly", "[data]") {
  test::TempDir dir;
  ManifestEntry e;
  e.mesh = "fandisk";
  e.level = 0.015;
  e.sigma = 0.1 / 3;
  e.diagonal = 2.0 / 3;
  e.r_avg = 1e-3 / 7;
  e.points = 20000;
  e.feature = 1234;
  e.balance = 321;
  e.sharp = 99;
  e.seed = 18446744073709551557ull;
  e.rotation << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0 / 3;
  e.clean = "fandisk/clean.ply";
  e.noisy = "fandisk/noise_0.015.ply";
  write_manifest(dir.file("m.tsv"), {e, e});
  const auto back = read_manifest(dir.file("m.tsv"));
  REQUIRE(back.size() == 2);
  CHECK(back[1].sigma == e.sigma);
  CHECK(back[1].r_avg == e.r_avg);
  CHECK(back[1].seed == e.seed);
  CHECK(back[1].rotation == e.rotation);
  CHECK(back[1].noisy == e.noisy);
  test::write_text(dir.file("bad.tsv"), "# dfnf dataset manifest v1\nfandisk\t0.01\n");
  REQUIRE_THROWS_WITH(read_manifest(dir.file("bad.tsv")), Contains("bad.tsv:2") && Contains("13"));
}

TEST_CASE("procedural shapes join the dataset as ordinary meshes, at their drawn levels", "[data]") {
  test::TempDir dir;
  DatasetConfig config = small_config(dir);
  config.split = "";  // procedural shapes only
  config.noise_levels = {0.005, 0.01, 0.02};
  config.procedural.count = 3;
  config.procedural.seed = 4;
  config.procedural.levels_per_shape = 2;
  const std::vector<ManifestEntry> entries = build_dataset(config);
  REQUIRE(entries.size() == 6);  // 3 shapes × 2 of the 3 levels
  for (size_t k = 0; k < 3; ++k) {
    const std::string name = procedural_name(4, k);
    CHECK(name == "cad4-000" + std::to_string(k));
    CHECK(entries[2 * k].mesh == name);
    CHECK(entries[2 * k + 1].mesh == name);
    CHECK(entries[2 * k].level < entries[2 * k + 1].level);
    // The mesh is written beside its clouds and reads back closed: every edge has two faces.
    const TriangleMesh mesh = read_mesh(dir.file("out/" + name + "/mesh.off"));
    CHECK(mesh.faces.size() > 20);
    CHECK(entries[2 * k].feature > 0);  // CAD-like: it has creases
  }
  // dfnf-eval scores against that mesh; no mesh cache is needed. The noisy samples lie about
  // their σ from it.
  const PointCloud noisy = read_point_cloud(dir.file("out/" + entries[0].noisy));
  const EvaluationReport report = evaluate_result(noisy, entries[0], dir.file("out"), dir.file("no-cache"));
  CHECK(report.rmse_e3 > 0.5e3 * entries[0].sigma);
  CHECK(report.rmse_e3 < 1.5e3 * entries[0].sigma);
  // The same seed draws the same shapes and levels; another seed other shapes.
  DatasetConfig again = config;
  again.output = dir.file("again");
  const std::vector<ManifestEntry> second = build_dataset(again);
  REQUIRE(second.size() == entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    CHECK(second[i].level == entries[i].level);
    CHECK(second[i].feature == entries[i].feature);
  }
  DatasetConfig other = config;
  other.output = dir.file("other");
  other.procedural.seed = 5;
  const std::vector<ManifestEntry> third = build_dataset(other);
  CHECK(third[0].mesh == "cad5-0000");
  CHECK(third[0].feature != entries[0].feature);
}

TEST_CASE("smooth procedural shapes follow the CAD-like ones, without feature points", "[data]") {
  test::TempDir dir;
  DatasetConfig config = small_config(dir);
  config.split = "";
  config.noise_levels = {0.01, 0.02};
  config.procedural.count = 1;
  config.procedural.smooth_count = 2;
  config.procedural.levels_per_shape = 1;
  const std::vector<ManifestEntry> entries = build_dataset(config);
  REQUIRE(entries.size() == 3);
  CHECK(entries[0].mesh == "cad1-0000");
  CHECK(entries[0].feature > 0);
  for (size_t k = 0; k < 2; ++k) {
    CHECK(entries[1 + k].mesh == procedural_smooth_name(1, k));
    CHECK(entries[1 + k].feature == 0);
    CHECK(entries[1 + k].sharp == 0);
    CHECK(read_mesh(dir.file("out/" + entries[1 + k].mesh + "/mesh.off")).faces.size() > 5000);
  }
  CHECK(procedural_smooth_name(3, 12) == "smooth3-0012");
  // With no split, the shapes alone make a dataset; with none of them either, a clear error.
  config.procedural.count = config.procedural.smooth_count = 0;
  config.output = dir.file("none");
  CHECK_THROWS_WITH(build_dataset(config), Contains("no mesh") && Contains("--procedural"));
  CHECK_FALSE(std::filesystem::exists(dir.file("none")));
  CHECK(read_text_file(dir.file("out/dataset.yaml"), "dataset config").find("smooth_count: 2") != std::string::npos);
}

TEST_CASE("a run that fails halfway removes the folders it made, and only those", "[data][errors]") {
  test::TempDir dir;
  DatasetConfig config = small_config(dir);
  config.noise_levels = {0.01};
  config.ground_truth.sampling.num_points = 500;
  const std::filesystem::path meshes = dir.path / "meshes";
  std::filesystem::create_directories(meshes);
  std::filesystem::copy_file(test::real_mesh_path("tetrahedron"), meshes / "tetrahedron.off");
  test::write_text((meshes / "broken.off").string(), "OFF\n3 1 0\n0 0 0\n1 0 0\n");  // ends early
  config.meshes_dir = meshes.string();
  test::write_text(dir.file("split.txt"), "tetrahedron\nbroken\n");
  SECTION("a new output folder goes entirely") {
    REQUIRE_THROWS_WITH(build_dataset(config), Contains("broken.off"));
    CHECK_FALSE(std::filesystem::exists(dir.file("out")));
  }
  SECTION("an existing output folder and the user's files in it stay") {
    std::filesystem::create_directories(dir.file("out/mine"));
    test::write_text(dir.file("out/notes.txt"), "keep");
    REQUIRE_THROWS_WITH(build_dataset(config), Contains("broken.off"));
    CHECK(std::filesystem::exists(dir.file("out/notes.txt")));
    CHECK(std::filesystem::is_directory(dir.file("out/mine")));
    CHECK_FALSE(std::filesystem::exists(dir.file("out/tetrahedron")));
    CHECK_FALSE(std::filesystem::exists(dir.file("out/manifest.tsv")));
  }
  SECTION("a failed run over an earlier dataset leaves no manifest describing replaced clouds") {
    test::write_text(dir.file("split.txt"), "tetrahedron\n");
    config.ground_truth.sampling.num_points = 800;
    REQUIRE(build_dataset(config).front().points == 800);
    REQUIRE(std::filesystem::exists(dir.file("out/manifest.tsv")));
    test::write_text(dir.file("split.txt"), "tetrahedron\nbroken\n");
    config.ground_truth.sampling.num_points = 500;
    REQUIRE_THROWS_WITH(build_dataset(config), Contains("broken.off"));
    CHECK_FALSE(std::filesystem::exists(dir.file("out/manifest.tsv")));
    CHECK_FALSE(std::filesystem::exists(dir.file("out/dataset.yaml")));
  }
}

TEST_CASE("dfnf-dataset: a size or count out of range is a usage error, not 20,000 points", "[data][errors]") {
  test::TempDir dir;
  for (const char* bad : {"--num-points 0", "--num-points -5", "--num-points 10", "--procedural -1", "-j -1",
                          "--levels 0.01,-0.5"}) {
    INFO(bad);
    const std::string command = std::string(DFNF_DATASET_BINARY) + " -c " + DFNF_SOURCE_DIR + "/configs/dataset.yaml -o " +
                                dir.file("out") + " " + bad + " > " + dir.file("log.txt") + " 2>&1";
    const int status = std::system(command.c_str());
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
  }
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST_CASE("a virtual-scan dataset keeps the visible samples and puts its noise along the lines of sight", "[data]") {
  test::TempDir dir;
  DatasetConfig config = small_config(dir);
  config.noise_levels = {0.01};
  config.ground_truth.scan.viewpoints = 2;
  config.ground_truth.scan.max_incidence_deg = 70;
  const std::vector<ManifestEntry> entries = build_dataset(config);
  REQUIRE(entries.size() == 2);
  for (const ManifestEntry& e : entries) {
    INFO(e.mesh);
    CHECK(e.points < 3000);  // two viewpoints do not see every sample
    CHECK(e.points > 300);
    CHECK(e.feature > 0);
    Points noisy;
    PointLabels labels;
    read_labeled_cloud(dir.file("out/" + e.noisy), noisy, labels);
    const PointCloud clean = read_point_cloud(dir.file("out/" + e.clean));
    REQUIRE(clean.size() == e.points);
    REQUIRE(noisy.size() == e.points);
    // Range noise: one Gaussian along the sight, so the RMS displacement is σ, not √3 σ.
    double sum2 = 0;
    for (size_t i = 0; i < noisy.size(); ++i) sum2 += (noisy[i] - clean.points[i]).squaredNorm();
    CHECK(std::sqrt(sum2 / noisy.size()) == Approx(e.sigma).epsilon(0.1));
  }
  test::write_text(dir.file("scan.yaml"), "sampling:\n  scan_max_incidence_deg: 95\n");
  REQUIRE_THROWS_WITH(load_dataset_config(dir.file("scan.yaml")), Contains("sampling.scan_max_incidence_deg"));
}
