// dfnf-info: what this machine gives dfnf: thread counts, the live BLAS, the mesh cache.
//
//   dfnf-info [--threads N]
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <filesystem>

#include "core/runtime.h"
#include "core/threads.h"
#include "data/dataset_config.h"
#include "nn/torch_runtime.h"

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  CLI::App app{"dfnf-info: the runtime dfnf sees"};
  int threads = 0;
  app.add_option("-j,--threads", threads, "threads, 0 = all cores")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const dfnf::TorchRuntimeInfo info = dfnf::configure_torch_runtime(threads);
    const std::string meshes = dfnf::default_meshes_dir();
    std::size_t count = 0;
    if (std::filesystem::is_directory(meshes))
      for (const auto& entry : std::filesystem::directory_iterator(meshes)) count += entry.path().extension() == ".off";
    std::printf("cores: %d\ntorch threads: %d\nBLAS: %s\nmeshes: %s (%zu .off files%s)\n", dfnf::resolve_threads(0),
                info.threads, info.blas.c_str(), meshes.c_str(), count,
                count ? "" : "; run datasets/get_meshes.sh");
    return info.reference_blas ? 2 : 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
