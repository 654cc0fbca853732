#define USE_C10D_GLOO
#include "train/distributed.h"

#include <chrono>
#include <thread>

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <cstdlib>

#include "core/error.h"

namespace dfnf {

struct Distributed::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

Distributed::Distributed() = default;
Distributed::~Distributed() = default;

Distributed::Distributed(const std::string& master_addr, int master_port, int rank, int world_size, double timeout_s,
                         double collective_timeout_s)
    : rank_(rank), world_size_(world_size) {
  if (world_size < 1 || rank < 0 || rank >= world_size)
    throw Error("distributed: RANK " + std::to_string(rank) + " is not in [0, WORLD_SIZE = " + std::to_string(world_size) + ")");
  if (master_port < 1 || master_port > 65535) throw Error("distributed: MASTER_PORT must be in 1..65535");
  if (world_size == 1) return;
  const auto timeout = std::chrono::milliseconds(static_cast<long>(timeout_s * 1000));
  impl_ = std::make_unique<Impl>();
  try {
    c10d::TCPStoreOptions options;
    options.port = static_cast<uint16_t>(master_port);
    options.isServer = rank == 0;
    options.numWorkers = static_cast<size_t>(world_size);
    options.timeout = timeout;
    options.waitWorkers = false;  // the check-in below reports a missing rank itself
    impl_->store = c10::make_intrusive<c10d::TCPStore>(master_addr, options);
    // Every rank checks in before the group connects, so that a missing rank is reported after
    // `timeout_s` (the group's own connection waits as long as a collective may).
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int64_t joined = impl_->store->add("dfnf/joined", 1);
    while (joined < world_size) {
      if (std::chrono::steady_clock::now() > deadline)
        throw Error("only " + std::to_string(joined) + " of WORLD_SIZE = " + std::to_string(world_size) +
                    " ranks joined within " + std::to_string(static_cast<int>(timeout_s)) + " s");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      joined = impl_->store->add("dfnf/joined", 0);
    }
    const double collective_s = collective_timeout_s > 0 ? collective_timeout_s : timeout_s;
    auto gloo = c10d::ProcessGroupGloo::Options::create(std::chrono::milliseconds(static_cast<long>(collective_s * 1000)));
    // Loopback for local ranks; otherwise the interface this host's name resolves to.
    const bool local = master_addr == "127.0.0.1" || master_addr == "localhost";
    gloo->devices.push_back(local ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                  : c10d::ProcessGroupGloo::createDefaultDevice());
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, rank, world_size, gloo);
  } catch (const std::exception& e) {
    throw Error("distributed: rank " + std::to_string(rank) + " could not join " + master_addr + ":" +
                std::to_string(master_port) + " (WORLD_SIZE " + std::to_string(world_size) + "): " + e.what());
  }
}

std::unique_ptr<Distributed> Distributed::from_environment(double collective_timeout_s) {
  auto get = [](const char* name) -> std::string {
    const char* v = std::getenv(name);
    return v ? v : "";
  };
  const std::string world = get("WORLD_SIZE");
  if (world.empty() || world == "1") return std::make_unique<Distributed>();
  auto number = [&](const char* name) {
    const std::string v = get(name);
    try {
      size_t used = 0;
      const int n = std::stoi(v, &used);
      if (used != v.size()) throw std::invalid_argument(v);
      return n;
    } catch (const std::exception&) {
      throw Error(std::string("distributed: environment variable ") + name + " = '" + v + "' is not an integer");
    }
  };
  const std::string addr = get("MASTER_ADDR").empty() ? "127.0.0.1" : get("MASTER_ADDR");
  const int port = get("MASTER_PORT").empty() ? 29500 : number("MASTER_PORT");
  return std::make_unique<Distributed>(addr, port, number("RANK"), number("WORLD_SIZE"), 120, collective_timeout_s);
}

void Distributed::broadcast_parameters(torch::nn::Module& module) {
  if (!impl_) return;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> tensors;
  for (auto& p : module.parameters()) tensors.push_back(p);
  for (auto& b : module.buffers()) tensors.push_back(b);
  for (auto& t : tensors) {
    std::vector<at::Tensor> one{t};
    impl_->group->broadcast(one)->wait();
  }
}

void Distributed::average_gradients(torch::nn::Module& module) {
  if (!impl_) return;
  std::vector<torch::Tensor> grads;
  for (auto& p : module.parameters())
    if (p.grad().defined()) grads.push_back(p.grad());
  if (grads.empty()) return;
  std::vector<at::Tensor> flat{torch::cat([&] {
    std::vector<torch::Tensor> views;
    for (auto& g : grads) views.push_back(g.reshape(-1));
    return views;
  }())};
  impl_->group->allreduce(flat)->wait();
  flat[0].div_(world_size_);
  int64_t offset = 0;
  for (auto& g : grads) {
    const int64_t n = g.numel();
    g.copy_(flat[0].slice(0, offset, offset + n).view_as(g));
    offset += n;
  }
}

double Distributed::sum(double value) {
  if (!impl_) return value;
  std::vector<at::Tensor> t{torch::tensor({value}, torch::kFloat64)};
  impl_->group->allreduce(t)->wait();
  return t[0].item<double>();
}

void Distributed::barrier() {
  if (!impl_) return;
  impl_->group->barrier()->wait();
}

}  // namespace dfnf
