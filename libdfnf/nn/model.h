#pragma once
/// \file
/// The three dfnf networks behind one handle: the classifier (LeNet) and the two normal
/// regressors (ResNet18 with 6 or 3 outputs).
#include <torch/torch.h>

#include <string>

#include "nn/lenet.h"
#include "nn/resnet_regressor.h"

namespace dfnf {

enum class ModelKind { Classifier, FeatureNormals, NonFeatureNormals };

/// "classifier", "feature", "nonfeature"; throws dfnf::Error for anything else.
ModelKind parse_model_kind(const std::string& name);
std::string model_kind_name(ModelKind kind);

class Model {
 public:
  /// For the normal nets, `resnet.outputs` follows the kind: 3 for the non-feature net; 7 for
  /// a feature net asked for 7 (pair + membership), else 6.
  Model(ModelKind kind, ResNetOptions resnet = {});

  torch::Tensor forward(const torch::Tensor& maps);
  torch::nn::Module& module();
  ModelKind kind() const { return kind_; }
  /// The side of the maps forward() takes: 32 for the classifier, resnet.input_size otherwise.
  int input_size() const;
  int outputs() const;

 private:
  ModelKind kind_;
  ResNetOptions resnet_options_;
  LeNet lenet_{nullptr};
  ResNetRegressor resnet_{nullptr};
};

}  // namespace dfnf
