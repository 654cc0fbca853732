#include "nn/model.h"

#include "core/error.h"

namespace dfnf {

ClassifierNet parse_classifier_net(const std::string& name, const std::string& where) {
  if (name == "lenet") return ClassifierNet::LeNet;
  if (name == "resnet") return ClassifierNet::ResNet;
  throw Error(where + ": unknown classifier net '" + name + "' (expected lenet or resnet)");
}

std::string classifier_net_name(ClassifierNet net) { return net == ClassifierNet::LeNet ? "lenet" : "resnet"; }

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

Model::Model(ModelKind kind, ResNetOptions resnet, ClassifierNet classifier_net)
    : kind_(kind), resnet_options_(std::move(resnet)) {
  if (kind == ModelKind::Classifier && classifier_net == ClassifierNet::LeNet) {
    lenet_ = LeNet();
  } else {
    if (kind == ModelKind::Classifier) resnet_options_.outputs = 2;
    else if (kind == ModelKind::NonFeatureNormals) resnet_options_.outputs = 3;
    else if (resnet_options_.outputs != 7) resnet_options_.outputs = 6;
    resnet_ = ResNetRegressor(resnet_options_);
  }
}

torch::Tensor Model::forward(const torch::Tensor& maps) {
  if (lenet_) return lenet_->forward(maps);
  // A ResNet classifier ends in LeNet's softmax, so that its rows (a, b) sum to 1 likewise.
  if (kind_ == ModelKind::Classifier) return torch::softmax(resnet_->forward(maps), 1);
  return resnet_->forward(maps);
}

void Model::prepare_for_inference() {
  module().eval();
  if (resnet_) resnet_->fold_batch_norms();
}

torch::nn::Module& Model::module() { return lenet_ ? static_cast<torch::nn::Module&>(*lenet_) : *resnet_; }

int Model::input_size() const { return lenet_ ? 32 : resnet_options_.input_size; }

int Model::outputs() const { return lenet_ ? 2 : resnet_options_.outputs; }

}  // namespace dfnf
