#include "nn/resnet_regressor.h"

#include "core/error.h"

namespace dfnf {

namespace nn = torch::nn;

namespace {
nn::Conv2d conv3x3(int in, int out, int stride) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, /*kernel_size=*/3).stride(stride).padding(1).bias(false));
}
}  // namespace

void validate(const ResNetOptions& o) {
  if (o.stem != "cifar" && o.stem != "imagenet")
    throw Error("resnet stem '" + o.stem + "' is unknown: use 'cifar' (the paper's) or 'imagenet'");
  if (o.width < 1) throw Error("resnet width must be at least 1");
  if (o.input_size != 48 && o.input_size != 32) throw Error("resnet input_size must be 48 or 32");
  if (o.outputs != 2 && o.outputs != 3 && o.outputs != 6 && o.outputs != 7)
    throw Error("resnet outputs must be 2 (classifier), 3 (non-feature), 6 (feature, ordered pair) or 7 (feature, unordered pair)");
}

BasicBlockImpl::BasicBlockImpl(int in_channels, int out_channels, int stride) {
  conv1_ = register_module("conv1", conv3x3(in_channels, out_channels, stride));
  bn1_ = register_module("bn1", nn::BatchNorm2d(out_channels));
  conv2_ = register_module("conv2", conv3x3(out_channels, out_channels, 1));
  bn2_ = register_module("bn2", nn::BatchNorm2d(out_channels));
  if (stride != 1 || in_channels != out_channels) {
    downsample_ = register_module(
        "downsample",
        nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in_channels, out_channels, /*kernel_size=*/1).stride(stride).bias(false)),
                       nn::BatchNorm2d(out_channels)));
  }
}

torch::Tensor FoldedConv::operator()(const torch::Tensor& x) const {
  return torch::conv2d(x, weight, bias, stride, padding);
}

FoldedConv fold(const torch::nn::Conv2d& conv, const torch::nn::BatchNorm2d& bn) {
  torch::NoGradGuard no_grad;
  const torch::Tensor scale = bn->weight / torch::sqrt(bn->running_var + bn->options.eps());
  FoldedConv f;
  f.weight = (conv->weight * scale.view({-1, 1, 1, 1})).contiguous();
  f.bias = (bn->bias - bn->running_mean * scale).contiguous();
  f.stride = conv->options.stride()->at(0);
  f.padding = c10::get<torch::ExpandingArray<2>>(conv->options.padding())->at(0);
  return f;
}

void BasicBlockImpl::fold_batch_norms() {
  folded1_ = fold(conv1_, bn1_);
  folded2_ = fold(conv2_, bn2_);
  if (downsample_)
    folded_downsample_ = fold(torch::nn::Conv2d(std::dynamic_pointer_cast<torch::nn::Conv2dImpl>(downsample_->children()[0])),
                              torch::nn::BatchNorm2d(std::dynamic_pointer_cast<torch::nn::BatchNorm2dImpl>(downsample_->children()[1])));
  folded_ = true;
}

torch::Tensor BasicBlockImpl::forward(torch::Tensor x) {
  if (folded_) {
    torch::Tensor out = folded1_(x).relu_();
    out = folded2_(out);
    out += downsample_ ? folded_downsample_(x) : x;
    return out.relu_();
  }
  torch::Tensor out = torch::relu(bn1_(conv1_(x)));
  out = bn2_(conv2_(out));
  return torch::relu(out + (downsample_ ? downsample_->forward(x) : x));
}

ResNetRegressorImpl::ResNetRegressorImpl(const ResNetOptions& options) : options_(options) {
  validate(options);
  const int w = options.width;
  if (options.stem == "cifar")
    conv1_ = register_module("conv1", conv3x3(1, w, 1));
  else
    conv1_ = register_module(
        "conv1", nn::Conv2d(nn::Conv2dOptions(1, w, /*kernel_size=*/7).stride(2).padding(3).bias(false)));
  bn1_ = register_module("bn1", nn::BatchNorm2d(w));
  auto layer = [](int in, int out, int stride) { return nn::Sequential(BasicBlock(in, out, stride), BasicBlock(out, out, 1)); };
  layer1_ = register_module("layer1", layer(w, w, 1));
  layer2_ = register_module("layer2", layer(w, 2 * w, 2));
  layer3_ = register_module("layer3", layer(2 * w, 4 * w, 2));
  layer4_ = register_module("layer4", layer(4 * w, 8 * w, 2));
  fc_ = register_module("fc", nn::Linear(8 * w, options.outputs));
}

torch::Tensor ResNetRegressorImpl::forward(torch::Tensor x) {
  const int s = options_.input_size;
  if (x.dim() != 4 || x.size(1) != 1 || x.size(2) != s || x.size(3) != s)
    throw Error("ResNet regressor expects B×1×" + std::to_string(s) + "×" + std::to_string(s) + " height maps, got " +
                c10::str(x.sizes()));
  if (folded_ && is_training()) throw Error("a ResNet with folded batch norms is for inference only");
  x = folded_ ? folded_stem_(x).relu_() : torch::relu(bn1_(conv1_(x)));
  if (options_.stem == "imagenet") x = torch::max_pool2d(x, /*kernel_size=*/3, /*stride=*/2, /*padding=*/1);
  x = layer4_->forward(layer3_->forward(layer2_->forward(layer1_->forward(x))));
  x = torch::adaptive_avg_pool2d(x, {1, 1}).flatten(1);
  return fc_(x);
}

void ResNetRegressorImpl::fold_batch_norms() {
  folded_stem_ = fold(conv1_, bn1_);
  for (const auto& layer : {layer1_, layer2_, layer3_, layer4_})
    for (size_t b = 0; b < layer->size(); ++b) layer->ptr<BasicBlockImpl>(b)->fold_batch_norms();
  folded_ = true;
}

}  // namespace dfnf
