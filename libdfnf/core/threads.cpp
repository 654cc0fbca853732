#include "core/threads.h"

#include <omp.h>

#include <string>

#include "core/error.h"

namespace dfnf {

int resolve_threads(int requested) {
  if (requested < 0)
    throw Error("threads = " + std::to_string(requested) + ": use 0 for all cores or a positive count");
  return requested > 0 ? requested : omp_get_num_procs();
}

}  // namespace dfnf
