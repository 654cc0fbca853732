#include "nn/torch_runtime.h"

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "core/runtime.h"
#include "core/threads.h"

namespace dfnf {

TorchRuntimeInfo configure_torch_runtime(int threads) {
  TorchRuntimeInfo info;
  const int count = resolve_threads(threads);
  torch::set_num_threads(count);
  info.threads = torch::get_num_threads();
  // A tiny matmul makes LibTorch load its BLAS, so that the report shows what is live.
  (void)torch::mm(torch::ones({4, 4}), torch::ones({4, 4}));
  info.blas = describe_live_blas();
  info.reference_blas = live_blas_is_reference();
  spdlog::info("torch threads: {}; BLAS: {}", info.threads, info.blas);
  if (info.reference_blas)
    spdlog::warn("the reference BLAS is live and is many times slower; run scripts/setup.sh to switch to OpenBLAS");
  return info;
}

}  // namespace dfnf
