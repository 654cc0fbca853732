#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "infer/model_set.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "fixtures.h"

using namespace dfnf;

TEST_CASE("the default model folder: DFNF_MODELS, then ./models/default, then beside the binary", "[infer]") {
  namespace fs = std::filesystem;
  const char* saved = std::getenv("DFNF_MODELS");
  const std::string saved_value = saved ? saved : "";
  setenv("DFNF_MODELS", "/somewhere/models", 1);
  CHECK(default_model_folder() == "/somewhere/models");
  unsetenv("DFNF_MODELS");
  const fs::path here = fs::current_path();
  test::TempDir dir;
  fs::current_path(dir.path);
  // No models/ here: the shipped folder of the source tree this test binary was built in.
  const std::string found = default_model_folder();
  fs::create_directories(dir.file("models/default"));
  const std::string local = default_model_folder();
  fs::current_path(here);
  if (saved) setenv("DFNF_MODELS", saved_value.c_str(), 1);
  CHECK(fs::equivalent(found, fs::path(DFNF_SOURCE_DIR) / "models/default"));
  CHECK(local == "models/default");
}
