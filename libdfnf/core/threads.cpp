#include "core/threads.h"

#include <omp.h>
#include <spdlog/spdlog.h>

#include <string>

#include "core/error.h"

namespace dfnf {

int resolve_threads(int requested) {
  if (requested < 0)
    throw Error("threads = " + std::to_string(requested) + ": use 0 for all cores or a positive count");
  return requested > 0 ? requested : omp_get_num_procs();
}

int cap_threads(int requested) {
  const int cores = omp_get_num_procs();
  if (requested <= cores) return requested;
  spdlog::warn("{} threads asked for, but this machine has {} cores: using {} (more only add overhead)", requested,
               cores, cores);
  return cores;
}

}  // namespace dfnf
