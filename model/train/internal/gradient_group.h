#pragma once
// The workers of a data-parallel job as one group (c10d ProcessGroupGloo): rank 0's weights
// to everyone, and gradients averaged over everyone, weighted by each worker's share of the
// batch, so that a step equals one process's step on the whole batch. LibTorch types: only
// the trainer includes it.
#include <torch/torch.h>

#include <memory>
#include <vector>

#include "model/train/data_parallel.h"

namespace reactgan {

class GradientGroup {
 public:
  // Connects to the job's rendezvous (rank 0 serves it); blocks until all have joined.
  explicit GradientGroup(const DataParallelOptions& options);
  ~GradientGroup();

  // Every tensor as rank 0 has it (in place).
  void broadcast(const std::vector<torch::Tensor>& tensors);
  // Each parameter's gradient becomes sum over workers of (weight_w * gradient_w): with
  // weight = this worker's share of the batch, the whole batch's mean gradient. A missing
  // gradient counts as zeros. One allreduce for all of them.
  void average_gradients(const std::vector<torch::Tensor>& parameters, double weight);
  // The sum over workers of each value (in place).
  void sum(std::vector<double>& values);

  int rank() const { return options_.rank; }
  int size() const { return options_.world_size; }

 private:
  struct Impl;
  DataParallelOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reactgan
