#include "model/train/internal/gradient_group.h"

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>

#include "core/error.h"

namespace reactgan {

void parse_master(const std::string& master, std::string& host, int& port) {
  const size_t colon = master.rfind(':');
  const std::string port_text = colon == std::string::npos ? "" : master.substr(colon + 1);
  char* end = nullptr;
  const long value = port_text.empty() ? 0 : std::strtol(port_text.c_str(), &end, 10);
  if (colon == 0 || colon == std::string::npos || !end || *end || value < 1 || value > 65535)
    throw InputError("--master " + master + ": expected HOST:PORT, e.g. 10.0.0.1:29500");
  host = master.substr(0, colon);
  port = static_cast<int>(value);
}

struct GradientGroup::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

GradientGroup::GradientGroup(const DataParallelOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  std::string host;
  int port = 0;
  parse_master(options.master, host, port);
  if (options.rank < 0 || options.rank >= options.world_size)
    throw InputError("--rank " + std::to_string(options.rank) + ": must be from 0 to " +
                     std::to_string(options.world_size - 1) + " (--world-size " +
                     std::to_string(options.world_size) + ")");
  try {
    c10d::TCPStoreOptions store_options;
    store_options.port = static_cast<std::uint16_t>(port);
    store_options.isServer = options.rank == 0;
    store_options.numWorkers = options.world_size;
    store_options.waitWorkers = true;
    store_options.timeout = std::chrono::minutes(5);
    impl_->store = c10::make_intrusive<c10d::TCPStore>(host, store_options);
    auto gloo = c10d::ProcessGroupGloo::Options::create();
    gloo->timeout = std::chrono::minutes(30);  // a slow worker's epoch end (validation)
    // This machine's address towards the master: loopback for a one-machine job.
    gloo->devices.push_back(host == "127.0.0.1" || host == "localhost"
                                ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                : c10d::ProcessGroupGloo::createDefaultDevice());
    impl_->group = c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, options.rank,
                                                               options.world_size, gloo);
  } catch (const std::exception& error) {
    throw InputError("data-parallel rendezvous at " + options.master + " (rank " +
                     std::to_string(options.rank) + " of " + std::to_string(options.world_size) +
                     ") failed: " + error.what());
  }
}

GradientGroup::~GradientGroup() = default;

void GradientGroup::broadcast(const std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> flat = {torch::cat([&] {
    std::vector<torch::Tensor> pieces;
    for (const torch::Tensor& tensor : tensors) pieces.push_back(tensor.detach().reshape(-1));
    return pieces;
  }())};
  c10d::BroadcastOptions options;
  options.rootRank = 0;
  impl_->group->broadcast(flat, options)->wait();
  int64_t offset = 0;
  for (const torch::Tensor& tensor : tensors) {
    tensor.detach().copy_(flat[0].narrow(0, offset, tensor.numel()).view_as(tensor));
    offset += tensor.numel();
  }
}

void GradientGroup::average_gradients(const std::vector<torch::Tensor>& parameters, double weight) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> pieces;
  for (const torch::Tensor& parameter : parameters)
    pieces.push_back(parameter.grad().defined()
                         ? parameter.grad().reshape(-1)
                         : torch::zeros({parameter.numel()}, parameter.options()));
  std::vector<torch::Tensor> flat = {torch::cat(pieces).mul_(weight)};
  impl_->group->allreduce(flat)->wait();
  int64_t offset = 0;
  for (const torch::Tensor& parameter : parameters) {
    const torch::Tensor average = flat[0].narrow(0, offset, parameter.numel()).view_as(parameter);
    if (parameter.grad().defined())
      parameter.mutable_grad().copy_(average);
    else
      parameter.mutable_grad() = average.clone();
    offset += parameter.numel();
  }
}

void GradientGroup::sum(std::vector<double>& values) {
  std::vector<torch::Tensor> flat = {torch::tensor(values, torch::kDouble)};
  impl_->group->allreduce(flat)->wait();
  for (size_t i = 0; i < values.size(); ++i)
    values[i] = flat[0][static_cast<int64_t>(i)].item<double>();
}

}  // namespace reactgan
