#include "nn/losses.h"

#include "core/error.h"

namespace dfnf {

torch::Tensor weighted_l2_loss(const torch::Tensor& output, const torch::Tensor& target, const torch::Tensor& weight) {
  if (output.sizes() != target.sizes() || output.dim() != 2 || weight.dim() != 1 || weight.size(0) != output.size(0))
    throw Error("weighted_l2_loss: output and target must be B×K and weight B; got " + c10::str(output.sizes()) + ", " +
                c10::str(target.sizes()) + ", " + c10::str(weight.sizes()));
  return (weight * (output - target).pow(2).sum(1)).mean();
}

torch::Tensor normal_l2_loss(const torch::Tensor& output, const torch::Tensor& target) {
  if (output.sizes() != target.sizes() || output.dim() != 2)
    throw Error("normal_l2_loss: output and target must both be B×K; got " + c10::str(output.sizes()) + " and " +
                c10::str(target.sizes()));
  return (output - target).pow(2).sum(1).mean();
}

}  // namespace dfnf
