#include "core/runtime.h"

#include <fstream>

#include <dlfcn.h>
#include <malloc.h>
#include <sys/resource.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace dfnf {

void tune_allocator() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

void release_free_memory() { malloc_trim(0); }

namespace {

// The file that provides sgemm_ to this process: the BLAS that LibTorch's calls land in.
// (openblas_get_config alone is not proof: LAPACK's alternative can load libopenblas while
// libblas.so.3 still points at the reference BLAS.)
std::string sgemm_provider() {
  void* symbol = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info;
  if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "";
  char resolved[PATH_MAX];
  return ::realpath(info.dli_fname, resolved) ? std::string(resolved) : std::string(info.dli_fname);
}

}  // namespace

std::string describe_live_blas() {
  const std::string path = sgemm_provider();
  if (path.empty()) return "none loaded";
  if (path.find("openblas") == std::string::npos) return "reference BLAS (" + path + ")";
  using ConfigFn = char* (*)();
  std::string text = "OpenBLAS";
  if (auto fn = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    text = fn();
    if (text.rfind("OpenBLAS", 0) != 0) text = "OpenBLAS " + text;
  }
  return text + " (" + path + ")";
}

bool live_blas_is_reference() { return describe_live_blas().rfind("reference", 0) == 0; }

std::string address_space_shortfall(const std::string& program, unsigned long long min_kib) {
  struct rlimit limit {};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return "";
  const unsigned long long kib = static_cast<unsigned long long>(limit.rlim_cur) / 1024;
  if (kib >= min_kib) return "";
  return program + ": the address-space limit (ulimit -v) is " + std::to_string(kib) + " KiB; LibTorch and OpenBLAS need " +
         std::to_string(min_kib) + " KiB or more, below which OpenBLAS can hang. Raise it, or bound resident memory " +
         "instead (a cgroup: docker run --memory, systemd-run -p MemoryMax=)";
}

bool refuse_low_address_space(const std::string& program) {
  const std::string why = address_space_shortfall(program);
  if (!why.empty()) std::fprintf(stderr, "%s\n", why.c_str());
  return !why.empty();
}

double process_status_mib(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
    std::getline(in, key);
  }
  return -1;
}

}  // namespace dfnf
