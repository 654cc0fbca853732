#include <torch/torch.h>  // before Catch: glog's CHECK must not replace Catch's

#include "nn/torch_runtime.h"

#include <catch2/catch.hpp>

using namespace dfnf;

TEST_CASE("torch threads are set explicitly and an optimized BLAS is live", "[nn]") {
  const TorchRuntimeInfo two = configure_torch_runtime(2);
  CHECK(two.threads == 2);
  CHECK(torch::get_num_threads() == 2);
  const TorchRuntimeInfo one = configure_torch_runtime(1);
  CHECK(one.threads == 1);
  // scripts/setup.sh installs OpenBLAS behind libblas.so.3; the reference BLAS is 15x slower.
  INFO(two.blas);
  CHECK_FALSE(two.reference_blas);
  CHECK(two.blas.find("OpenBLAS") != std::string::npos);
}
