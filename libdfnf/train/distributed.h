#pragma once
/// \file
/// Data-parallel training across processes or machines with LibTorch's own c10d:
/// ProcessGroupGloo over a TCPStore rendezvous, configured as with torchrun from
/// MASTER_ADDR, MASTER_PORT, RANK and WORLD_SIZE.
///
/// There is no C++ DistributedDataParallel: parameters are broadcast from rank 0 once, and
/// after every backward pass the gradients are flattened, all-reduced and divided by the
/// world size. With equal local batches that is the gradient of the global batch (exactly,
/// for nets without BatchNorm; BatchNorm normalizes with each rank's local statistics).
#include <torch/torch.h>

#include <memory>
#include <string>

namespace dfnf {

class Distributed {
 public:
  /// A single process (rank 0 of 1): every call is a no-op.
  Distributed();
  /// Joins the group. Throws dfnf::Error for a bad rank/size or a failed rendezvous (timeout
  /// in seconds), naming the address. A collective waits at most `collective_timeout_s` for
  /// the slowest rank (0: the rendezvous's timeout).
  Distributed(const std::string& master_addr, int master_port, int rank, int world_size, double timeout_s = 120,
              double collective_timeout_s = 0);
  ~Distributed();

  /// From MASTER_ADDR, MASTER_PORT, RANK, WORLD_SIZE; a single process if WORLD_SIZE is unset or 1.
  static std::unique_ptr<Distributed> from_environment(double collective_timeout_s = 0);

  int rank() const { return rank_; }
  int world_size() const { return world_size_; }
  bool is_main() const { return rank_ == 0; }

  /// Rank 0's values of all parameters and buffers to every rank.
  void broadcast_parameters(torch::nn::Module& module);
  /// Averages the gradients of `module` over the ranks.
  void average_gradients(torch::nn::Module& module);
  /// Sum of `value` over the ranks.
  double sum(double value);
  /// Waits for every rank.
  void barrier();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, world_size_ = 1;
};

}  // namespace dfnf
