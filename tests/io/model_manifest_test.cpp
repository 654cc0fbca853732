#include "io/model_manifest.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "fixtures.h"

using namespace dfnf;
using Catch::Matchers::Contains;

namespace {

void fake_model_folder(const test::TempDir& dir) {
  for (const char* kind : {"classifier", "feature", "nonfeature"}) {
    const std::string k = kind;
    test::write_text(dir.file(k + "/best.pt"), "weights of " + k);
    test::write_text(dir.file(k + "/config.yaml"), "model: " + k + "\n");
    test::write_text(dir.file(k + "/metrics.csv"),
                     "epoch,lr,train_loss,val_loss,precision,recall,rms_angle_deg,samples_per_s,loader_share,seconds\n"
                     "1,0.001,0.5,0.40,0.8,0.2,20.0,100,0.1,1\n"
                     "2,0.001,0.4,0.30,0.9,0.3,15.0,100,0.1,2\n"
                     "3,0.001,0.3,0.35,0.7,0.1,18.0,100,0.1,3\n");
  }
}

}  // namespace

TEST_CASE("a model manifest round-trips and verifies every checksum", "[infer]") {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path / "classifier");
  std::filesystem::create_directories(dir.path / "feature");
  std::filesystem::create_directories(dir.path / "nonfeature");
  fake_model_folder(dir);
  CHECK_FALSE(verify_model_folder(dir.path.string()));  // no manifest yet
  ModelManifest m = describe_model_folder(dir.path.string());
  REQUIRE(m.models.size() == 3);
  CHECK(m.models[0].epochs == 3);
  CHECK(m.models[0].best_epoch == 2);  // lowest validation loss
  CHECK(m.models[0].rms_angle_deg == 15.0);
  CHECK(m.files.size() == 9);
  m.commit = "abc123";
  m.config = "configs/cpu.yaml";
  m.training_meshes = {"fandisk", "cube"};
  m.noise_levels = {0.005, 0.01};
  m.procedural_cad = 300;
  m.procedural_smooth = 100;
  write_model_manifest(dir.path.string(), m);
  const ModelManifest back = read_model_manifest(dir.file("manifest.json"));
  CHECK(back.files == m.files);
  CHECK(back.procedural_cad == 300);
  CHECK(back.procedural_smooth == 100);
  CHECK(back.training_meshes == m.training_meshes);
  CHECK(back.noise_levels == m.noise_levels);
  CHECK(verify_model_folder(dir.path.string()));

  test::write_text(dir.file("feature/best.pt"), "weights of another model");
  REQUIRE_THROWS_WITH(verify_model_folder(dir.path.string()), Contains("feature/best.pt") && Contains("does not match"));
  std::filesystem::remove(dir.path / "feature/best.pt");
  REQUIRE_THROWS_WITH(verify_model_folder(dir.path.string()), Contains("feature/best.pt: missing"));
}

TEST_CASE("a malformed model manifest names the file and the key", "[infer][errors]") {
  test::TempDir dir;
  test::write_text(dir.file("manifest.json"), "{\"format\": \"dfnf-models\", \"version\": 1,\n \"commit\": [1, 2");
  REQUIRE_THROWS_WITH(read_model_manifest(dir.file("manifest.json")), Contains("manifest.json") && Contains("JSON"));
  test::write_text(dir.file("manifest.json"), "{\"format\": \"dfnf-models\", \"version\": 1}");
  REQUIRE_THROWS_WITH(read_model_manifest(dir.file("manifest.json")), Contains("missing key 'commit'"));
  test::write_text(dir.file("manifest.json"), "{\"format\": \"other\", \"version\": 1}");
  REQUIRE_THROWS_WITH(read_model_manifest(dir.file("manifest.json")), Contains("dfnf-models"));
}

TEST_CASE("a manifest's procedural shapes are optional but must be counts", "[infer][errors]") {
  test::TempDir dir;
  const std::string head =
      "{\"format\": \"dfnf-models\", \"version\": 1, \"commit\": \"c\", \"config\": \"x.yaml\",\n"
      " \"training_meshes\": [\"cube\"], ";
  const std::string tail = "\"validation_meshes\": [], \"noise_levels\": [0.01], \"models\": [], \"files\": {}}";
  test::write_text(dir.file("manifest.json"), head + tail);
  const ModelManifest old = read_model_manifest(dir.file("manifest.json"));
  CHECK(old.procedural_cad == 0);
  CHECK(old.procedural_smooth == 0);
  test::write_text(dir.file("manifest.json"), head + "\"procedural_shapes\": {\"cad\": 12}, " + tail);
  REQUIRE_THROWS_WITH(read_model_manifest(dir.file("manifest.json")), Contains("missing key 'smooth'"));
  test::write_text(dir.file("manifest.json"), head + "\"procedural_shapes\": {\"cad\": -1, \"smooth\": 0}, " + tail);
  REQUIRE_THROWS_WITH(read_model_manifest(dir.file("manifest.json")), Contains("procedural_shapes"));
}
