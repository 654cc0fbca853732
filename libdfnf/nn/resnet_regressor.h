#pragma once
/// \file
/// The normal regressors (paper §6): ResNet18 (BasicBlock ×[2,2,2,2]) on 1-channel height maps
/// with a linear head: 6 outputs (dominant and secondary normal) for feature points, 3 for
/// non-feature points, in the patch's eigen-space.
///
/// Options: the stem ("cifar": the paper's 3×3 stride-1 conv; "imagenet": 7×7 stride-2 conv
/// and a 3×3 stride-2 max-pool, 16× fewer activations), the base width (64 in the paper) and
/// the input size (48 in the paper; 32 resizes the maps first). The head is a global average
/// pool: for a 32×32 input with the CIFAR stem it equals the paper's 4×4 pool.
/// Module names follow torchvision (conv1, bn1, layer1..4, fc) and are the checkpoint format.
#include <torch/torch.h>

#include <string>

namespace dfnf {

struct ResNetOptions {
  std::string stem = "cifar";  ///< "cifar" or "imagenet"
  int width = 64;              ///< channels of layer1; layers 2-4 double it
  int input_size = 48;         ///< 48 or 32 (the loader resizes)
  int outputs = 3;             ///< 2 classifier; 3 non-feature; feature: 6 (ordered pair) or 7 (pair + membership logit)
};

/// Throws dfnf::Error for an unknown stem, a width < 1, or outputs other than 2, 3, 6 or 7.
void validate(const ResNetOptions& options);

/// A convolution with its batch norm folded in, for inference: conv(x, W·s, β − μ·s) with
/// s = γ / √(σ² + ε), the same function as bn(conv(x)) in eval mode up to float rounding.
struct FoldedConv {
  torch::Tensor weight, bias;
  int64_t stride = 1, padding = 0;
  torch::Tensor operator()(const torch::Tensor& x) const;
};
FoldedConv fold(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn);

class BasicBlockImpl : public torch::nn::Module {
 public:
  BasicBlockImpl(int in_channels, int out_channels, int stride);
  torch::Tensor forward(torch::Tensor x);
  /// Folds each batch norm into its convolution (see ResNetRegressorImpl::fold_batch_norms).
  void fold_batch_norms();

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr};
  torch::nn::Sequential downsample_{nullptr};
  bool folded_ = false;
  FoldedConv folded1_, folded2_, folded_downsample_;
};
TORCH_MODULE(BasicBlock);

class ResNetRegressorImpl : public torch::nn::Module {
 public:
  explicit ResNetRegressorImpl(const ResNetOptions& options = {});
  /// x: B×1×S×S (S = input_size) → B×outputs.
  torch::Tensor forward(torch::Tensor x);
  const ResNetOptions& options() const { return options_; }
  /// For inference only: from now on forward() runs each convolution with its batch norm's
  /// running statistics folded in (FoldedConv), which saves a pass over every activation. The
  /// parameters stay as they are, so a checkpoint is unchanged; forward() throws dfnf::Error in
  /// training mode once folded.
  void fold_batch_norms();

 private:
  ResNetOptions options_;
  bool folded_ = false;
  FoldedConv folded_stem_;
  torch::nn::Conv2d conv1_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr};
  torch::nn::Sequential layer1_{nullptr}, layer2_{nullptr}, layer3_{nullptr}, layer4_{nullptr};
  torch::nn::Linear fc_{nullptr};
};
TORCH_MODULE(ResNetRegressor);

}  // namespace dfnf
