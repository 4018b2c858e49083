#pragma once
// What the hand-written autograd operations (fused_attention, fused_decoder) share: the
// autograd types and Eigen views of tensors' float buffers, and the parallel loop.
#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <Eigen/Core>

namespace reactgan::fused {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;
using Vector = Eigen::Map<Eigen::VectorXf>;
using ConstVector = Eigen::Map<const Eigen::VectorXf>;
using Array = Eigen::Map<Eigen::ArrayXf>;
using ConstArray = Eigen::Map<const Eigen::ArrayXf>;

}  // namespace reactgan::fused
