#pragma once
/// \file
/// The three dfnf networks behind one handle: the classifier (LeNet, or a ResNet18 with two
/// softmax outputs) and the two normal regressors (ResNet18 with 7, 6 or 3 outputs).
#include <torch/torch.h>

#include <string>

#include "nn/lenet.h"
#include "nn/resnet_regressor.h"

namespace dfnf {

enum class ModelKind { Classifier, FeatureNormals, NonFeatureNormals };

/// The classifier's network: the paper's LeNet on 32×32 maps, or the normal nets' ResNet18
/// (resnet options: stem, width, input size) ending in the same two softmax outputs.
enum class ClassifierNet { LeNet, ResNet };

/// "lenet" or "resnet"; throws dfnf::Error naming `where` for anything else.
ClassifierNet parse_classifier_net(const std::string& name, const std::string& where);
std::string classifier_net_name(ClassifierNet net);

/// "classifier", "feature", "nonfeature"; throws dfnf::Error for anything else.
ModelKind parse_model_kind(const std::string& name);
std::string model_kind_name(ModelKind kind);

class Model {
 public:
  /// For the normal nets, `resnet.outputs` follows the kind: 3 for the non-feature net; 7 for
  /// a feature net asked for 7 (pair + membership), else 6. `classifier_net` matters only for
  /// the classifier; a ResNet classifier has 2 outputs.
  Model(ModelKind kind, ResNetOptions resnet = {}, ClassifierNet classifier_net = ClassifierNet::LeNet);

  torch::Tensor forward(const torch::Tensor& maps);
  torch::nn::Module& module();
  /// For inference: puts the net in eval mode and folds a ResNet's batch norms into its
  /// convolutions (ResNetRegressorImpl::fold_batch_norms); LeNet has none. Outputs equal the
  /// unfolded net's up to float rounding.
  void prepare_for_inference();
  ModelKind kind() const { return kind_; }
  /// The side of the maps forward() takes: 32 for LeNet, resnet.input_size otherwise.
  int input_size() const;
  int outputs() const;

 private:
  ModelKind kind_;
  ResNetOptions resnet_options_;
  LeNet lenet_{nullptr};
  ResNetRegressor resnet_{nullptr};
};

}  // namespace dfnf
