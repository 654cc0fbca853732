#include "core/runtime.h"

#include <dlfcn.h>
#include <link.h>
#include <malloc.h>

#include <climits>
#include <cstdlib>
#include <cstring>

namespace dfnf {

void tune_allocator() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

namespace {

int find_libblas(struct dl_phdr_info* info, size_t, void* out) {
  if (info->dlpi_name && std::strstr(info->dlpi_name, "libblas.so")) {
    *static_cast<std::string*>(out) = info->dlpi_name;
    return 1;
  }
  return 0;
}

std::string loaded_libblas_path() {
  std::string path;
  dl_iterate_phdr(find_libblas, &path);
  if (path.empty()) return path;
  char resolved[PATH_MAX];
  return ::realpath(path.c_str(), resolved) ? std::string(resolved) : path;
}

}  // namespace

std::string describe_live_blas() {
  // OpenBLAS announces itself through openblas_get_config(); the reference BLAS has no such symbol.
  using ConfigFn = char* (*)();
  if (auto fn = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    std::string text = std::string("OpenBLAS ") + fn();
    const std::string path = loaded_libblas_path();
    if (!path.empty()) text += " (" + path + ")";
    return text;
  }
  const std::string path = loaded_libblas_path();
  if (path.empty()) return "none loaded";
  return "reference BLAS (" + path + ")";
}

bool live_blas_is_reference() { return describe_live_blas().rfind("reference", 0) == 0; }

}  // namespace dfnf
