#pragma once
// The noise z of a model with a sampler (ModelConfig::noise_dims): sample k of a seed is
// the same z on every machine and in every front end (react, eval, the Blender add-on), so
// `react --samples 5 --seed 3` can be regenerated, and eval scores the samples react gives.
#include <cstdint>
#include <vector>

namespace reactgan::runtime {

// dims values from N(0, 1) for sample (1-based) of seed: splitmix64 and Box-Muller in
// double, so the values do not depend on the compiler's or the library's random engines.
std::vector<float> reaction_noise(int dims, uint64_t seed, int sample);

}  // namespace reactgan::runtime
