#pragma once
/// \file
/// The feature classifier (paper §5): LeNet on 1×32×32 height maps, 2 outputs (a, b).
///
///   C1 conv 6@5×5 → ReLU → max-pool 2 → C3 conv 16@5×5 → ReLU → max-pool 2 →
///   C5 conv 120@5×5 → ReLU → F6 linear 84 → ReLU → output linear 2 → softmax
///
/// The output nonlinearity is a softmax, so a, b ∈ (0, 1) and a + b = 1: the paper's score
/// ϖ = a/(a+b) is always defined and equals a. ReLU replaces LeNet-5's scaled tanh.
/// Module names (c1, c3, c5, f6, output) are the checkpoint format: do not rename them.
#include <torch/torch.h>

namespace dfnf {

class LeNetImpl : public torch::nn::Module {
 public:
  LeNetImpl();
  /// x: B×1×32×32 → B×2, rows (a, b) summing to 1.
  torch::Tensor forward(torch::Tensor x);
  /// ϖ = a/(a+b) from forward()'s output: B.
  static torch::Tensor score(const torch::Tensor& output);

 private:
  torch::nn::Conv2d c1_{nullptr}, c3_{nullptr}, c5_{nullptr};
  torch::nn::Linear f6_{nullptr}, output_{nullptr};
};
TORCH_MODULE(LeNet);

}  // namespace dfnf
