#pragma once
/// \file
/// LibTorch process set-up. LibTorch's default here is 1 thread even on 2 cores, so every
/// torch-linked binary calls this with the configured count.
#include <string>

namespace dfnf {

struct TorchRuntimeInfo {
  int threads = 0;   ///< what torch::get_num_threads() reports after the call
  std::string blas;  ///< describe_live_blas()
  bool reference_blas = false;
};

/// Sets torch's intra-op thread count (0 = all cores) and reports the live BLAS. Logs both,
/// and warns when the slow reference BLAS is live (run scripts/setup.sh to switch).
TorchRuntimeInfo configure_torch_runtime(int threads);

}  // namespace dfnf
