#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "data/dataset_config.h"
#include "io/model_manifest.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"

using namespace dfnf;

// Every input that once crashed a reader under scripts/fuzz.sh, kept in tests/data/regressions/:
// it must now be read or rejected with a dfnf::Error, by every reader that takes its extension.
TEST_CASE("inputs that crashed a reader under fuzzing now read or fail cleanly", "[io][errors][fuzz]") {
  const std::filesystem::path folder = std::filesystem::path(DFNF_SOURCE_DIR) / "tests/data/regressions";
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string path = entry.path().string(), ext = entry.path().extension().string();
    if (ext == ".md") continue;
    INFO(path);
    ++files;
    auto clean = [&](auto&& read) {
      try {
        read();
      } catch (const Error&) {
      }
    };
    if (ext == ".xyz" || ext == ".pts" || ext == ".csv" || ext == ".pcd") {
      CHECK_NOTHROW(clean([&] { read_point_cloud(path); }));
    } else if (ext == ".ply" || ext == ".off" || ext == ".obj") {
      CHECK_NOTHROW(clean([&] { read_point_cloud(path); }));
      CHECK_NOTHROW(clean([&] { read_mesh(path); }));
    } else if (ext == ".yaml") {
      CHECK_NOTHROW(clean([&] { load_dataset_config(path); }));
    } else if (ext == ".json") {
      CHECK_NOTHROW(clean([&] { read_model_manifest(path); }));
    } else {
      FAIL("unexpected file in tests/data/regressions: " + path);
    }
  }
  CHECK(files >= 3);  // the three inputs the first fuzzing run found (tests/data/regressions/README.md)
}
