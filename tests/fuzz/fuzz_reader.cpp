// libFuzzer harness for one of dfnf's readers, chosen at compile time by DFNF_FUZZ_TARGET
// (xyz, pts, csv, pcd, ply, off, obj, yaml, manifest). Each input is written to a file with the matching
// extension and read as a user's file would be. A dfnf::Error is the expected answer to bad
// input; any other exception, a crash, a hang or a sanitizer report is a bug.
//   scripts/fuzz.sh SECONDS   builds every target with clang and runs each for SECONDS.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "core/error.h"
#include "data/dataset_config.h"
#include "io/model_manifest.h"
#include "io/point_cloud_io.h"
#include "io/read_mesh.h"

#define DFNF_STRINGIFY2(x) #x
#define DFNF_STRINGIFY(x) DFNF_STRINGIFY2(x)

namespace {

const std::string kTarget = DFNF_STRINGIFY(DFNF_FUZZ_TARGET);

std::string input_path() {
  const std::string extension = kTarget == "yaml" ? "yaml" : kTarget == "manifest" ? "json" : kTarget;
  return "/tmp/dfnf-fuzz-" + std::to_string(::getpid()) + "." + extension;
}

void read_as_target(const std::string& path) {
  if (kTarget == "xyz" || kTarget == "pts" || kTarget == "csv" || kTarget == "pcd" || kTarget == "ply") {
    dfnf::read_point_cloud(path);
    if (kTarget == "ply") dfnf::read_mesh(path);
    if (kTarget == "csv") dfnf::read_point_cloud(path, {"x,y,z,r,g,b"});
  } else if (kTarget == "off" || kTarget == "obj") {
    dfnf::read_mesh(path);
    dfnf::read_point_cloud(path);
  } else if (kTarget == "yaml") {
    dfnf::load_dataset_config(path);
  } else if (kTarget == "manifest") {
    dfnf::read_model_manifest(path);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = input_path();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    read_as_target(path);
  } catch (const dfnf::Error&) {
    // A clear error: the expected answer to malformed input.
  }
  return 0;
}
