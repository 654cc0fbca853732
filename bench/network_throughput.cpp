// The networks' own speed on synthetic height maps of the right shape, on 2 threads by default:
// training (forward + backward + Adam step) and inference samples per second, per variant,
// inference also with the batch norms folded into the convolutions, as dfnf-infer runs it.
// Compare the training figure with the trainer's samples/s (metrics.csv) to see what the
// on-the-fly loader costs.
//
//   build/bench/network_throughput [--threads 2] [--seconds 3] [--variants cifar:64:48,imagenet:32:48]
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "core/runtime.h"
#include "nn/losses.h"
#include "nn/model.h"

using namespace dfnf;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Runs `step` repeatedly for about `budget` seconds after one warm-up; returns calls per second.
template <class F>
double rate(F step, double budget) {
  step();
  const auto start = std::chrono::steady_clock::now();
  int calls = 0;
  do {
    step();
    ++calls;
  } while (seconds_since(start) < budget);
  return calls / seconds_since(start);
}

void measure(ModelKind kind, const ResNetOptions& options, int batch, double budget) {
  Model model(kind, options);
  const int s = model.input_size();
  torch::optim::Adam adam(model.module().parameters(), torch::optim::AdamOptions(1e-3));
  const torch::Tensor x = torch::randn({batch, 1, s, s}) * 0.1;
  const torch::Tensor y = torch::rand({batch, model.outputs()});
  const torch::Tensor w = torch::ones({batch});
  model.module().train();
  const double train = rate(
      [&] {
        adam.zero_grad();
        const torch::Tensor out = model.forward(x);
        const torch::Tensor loss = kind == ModelKind::Classifier ? weighted_l2_loss(out, y, w) : normal_l2_loss(out, y);
        loss.backward();
        adam.step();
      },
      budget);
  model.module().eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor xi = torch::randn({256, 1, s, s}) * 0.1;
  const double infer = rate([&] { (void)model.forward(xi); }, budget);
  model.prepare_for_inference();  // as dfnf-infer loads it: batch norms folded
  const double folded = rate([&] { (void)model.forward(xi); }, budget);
  const std::string name = kind == ModelKind::Classifier
                               ? std::string("lenet 32")
                               : options.stem + " w" + std::to_string(options.width) + " " + std::to_string(s);
  std::printf("%-22s %-10s train %8.0f samples/s (batch %d)   inference %8.0f maps/s, %8.0f folded\n", name.c_str(),
              model_kind_name(kind).c_str(), train * batch, batch, infer * 256, folded * 256);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  tune_allocator();
  CLI::App app{"network throughput on synthetic maps"};
  int threads = 2, batch = 64;
  double seconds = 3;
  std::vector<std::string> variants{"cifar:64:48", "cifar:32:32", "imagenet:64:48", "imagenet:32:48", "imagenet:16:48",
                                    "imagenet:32:32"};
  app.add_option("--threads", threads);
  app.add_option("--batch", batch);
  app.add_option("--seconds", seconds, "time per measurement");
  app.add_option("--variants", variants, "stem:width:input_size")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  try {
    torch::set_num_threads(threads);
    std::printf("threads %d, BLAS %s\n", torch::get_num_threads(), describe_live_blas().c_str());
    measure(ModelKind::Classifier, {}, batch, seconds);
    for (const std::string& v : variants) {
      ResNetOptions o;
      const size_t a = v.find(':'), b = v.rfind(':');
      if (a == std::string::npos || a == b) throw Error("variant '" + v + "' must be stem:width:input_size");
      o.stem = v.substr(0, a);
      o.width = std::stoi(v.substr(a + 1, b - a - 1));
      o.input_size = std::stoi(v.substr(b + 1));
      measure(ModelKind::FeatureNormals, o, batch, seconds);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
