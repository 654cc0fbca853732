#include "nn/lenet.h"

#include "core/error.h"

namespace dfnf {

namespace nn = torch::nn;

LeNetImpl::LeNetImpl() {
  c1_ = register_module("c1", nn::Conv2d(nn::Conv2dOptions(1, 6, /*kernel_size=*/5)));
  c3_ = register_module("c3", nn::Conv2d(nn::Conv2dOptions(6, 16, /*kernel_size=*/5)));
  c5_ = register_module("c5", nn::Conv2d(nn::Conv2dOptions(16, 120, /*kernel_size=*/5)));
  f6_ = register_module("f6", nn::Linear(120, 84));
  output_ = register_module("output", nn::Linear(84, 2));
}

torch::Tensor LeNetImpl::forward(torch::Tensor x) {
  if (x.dim() != 4 || x.size(1) != 1 || x.size(2) != 32 || x.size(3) != 32)
    throw Error("LeNet expects B×1×32×32 height maps, got " + c10::str(x.sizes()));
  x = torch::max_pool2d(torch::relu(c1_(x)), 2);
  x = torch::max_pool2d(torch::relu(c3_(x)), 2);
  x = torch::relu(c5_(x)).flatten(1);
  x = torch::relu(f6_(x));
  return torch::softmax(output_(x), /*dim=*/1);
}

torch::Tensor LeNetImpl::score(const torch::Tensor& output) {
  return output.select(1, 0) / output.sum(1);
}

}  // namespace dfnf
