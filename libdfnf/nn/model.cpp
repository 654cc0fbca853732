#include "nn/model.h"

#include "core/error.h"

namespace dfnf {

ModelKind parse_model_kind(const std::string& name) {
  if (name == "classifier") return ModelKind::Classifier;
  if (name == "feature") return ModelKind::FeatureNormals;
  if (name == "nonfeature") return ModelKind::NonFeatureNormals;
  throw Error("model kind '" + name + "' is unknown: use classifier, feature or nonfeature");
}

std::string model_kind_name(ModelKind kind) {
  switch (kind) {
    case ModelKind::Classifier: return "classifier";
    case ModelKind::FeatureNormals: return "feature";
    case ModelKind::NonFeatureNormals: return "nonfeature";
  }
  return "?";
}

Model::Model(ModelKind kind, ResNetOptions resnet) : kind_(kind), resnet_options_(std::move(resnet)) {
  if (kind == ModelKind::Classifier) {
    lenet_ = LeNet();
  } else {
    if (kind == ModelKind::NonFeatureNormals) resnet_options_.outputs = 3;
    else if (resnet_options_.outputs != 7) resnet_options_.outputs = 6;
    resnet_ = ResNetRegressor(resnet_options_);
  }
}

torch::Tensor Model::forward(const torch::Tensor& maps) { return lenet_ ? lenet_->forward(maps) : resnet_->forward(maps); }

torch::nn::Module& Model::module() { return lenet_ ? static_cast<torch::nn::Module&>(*lenet_) : *resnet_; }

int Model::input_size() const { return kind_ == ModelKind::Classifier ? 32 : resnet_options_.input_size; }

int Model::outputs() const { return kind_ == ModelKind::Classifier ? 2 : resnet_options_.outputs; }

}  // namespace dfnf
