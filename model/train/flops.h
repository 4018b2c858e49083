#pragma once
// Analytic floating-point operation counts of the generator (multiply and add count as
// two), to compare measured speed with what the machine's GEMM rate allows.
#include "model/runtime/model_config.h"

namespace reactgan {

// One forward pass over a sequence of `frames` frames (batch 1).
double generator_forward_flops(const ModelConfig& config, int frames);
// One training step's generator work: forward plus backward (about twice the forward).
inline double generator_training_flops(const ModelConfig& config, int frames) {
  return 3.0 * generator_forward_flops(config, frames);
}

}  // namespace reactgan
