#pragma once
// The tiny training set-up shared by the trainer tests and the distributed helper.
#include <string>

#include "nn/train_config.h"

namespace dfnf::test {

/// configs/tiny.yaml's model `kind`, on `manifest`, writing into `output`, on 1 thread.
inline TrainConfig tiny_config(ModelKind kind, const std::string& manifest, const std::string& output) {
  for (TrainConfig c : load_train_configs(std::string(DFNF_SOURCE_DIR) + "/configs/tiny.yaml"))
    if (c.kind == kind) {
      c.data.manifest = manifest;
      c.run.output = output;
      c.run.threads = 1;
      return c;
    }
  throw std::runtime_error("configs/tiny.yaml lacks a model");
}

}  // namespace dfnf::test
