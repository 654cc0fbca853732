// Test helper: trains the tiny classifier for K steps as one rank of a c10d group (from
// MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE) and writes its final parameters, flattened,
// to OUT (torch::save). Used by distributed_test.cpp, which starts two of these.
//
//   dfnf_distributed_helper MANIFEST RUN_DIR STEPS OUT
#include <torch/torch.h>

#include <cstdio>

#include "core/runtime.h"
#include "train/distributed.h"
#include "train/tiny_training.h"
#include "train/trainer.h"

int main(int argc, char** argv) {
  dfnf::tune_allocator();
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s MANIFEST RUN_DIR STEPS OUT\n", argv[0]);
    return 2;
  }
  try {
    auto dist = dfnf::Distributed::from_environment();
    dfnf::TrainConfig c = dfnf::test::tiny_config(dfnf::ModelKind::Classifier, argv[1], argv[2]);
    c.run.max_steps = std::atoi(argv[3]);
    c.run.epochs = 1;
    c.augment.flip_axes = true;
    dfnf::TrainOptions options;
    options.distributed = dist.get();
    options.progress = false;
    const std::string out = argv[4];
    options.on_done = [&](dfnf::Model& model) {
      std::vector<torch::Tensor> flat;
      for (const auto& p : model.module().parameters()) flat.push_back(p.detach().reshape(-1));
      torch::save(torch::cat(flat), out);
    };
    dfnf::train_model(c, options);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rank error: %s\n", e.what());
    return 1;
  }
}
