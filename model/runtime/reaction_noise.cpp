#include "model/runtime/reaction_noise.h"

#include <cmath>

namespace reactgan::runtime {

namespace {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in (0, 1], so that the logarithm below is finite.
double uniform(uint64_t& state) {
  return (static_cast<double>(splitmix64(state) >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

std::vector<float> reaction_noise(int dims, uint64_t seed, int sample) {
  uint64_t state = seed * 0x100000001B3ull + static_cast<uint64_t>(sample);
  splitmix64(state);  // decorrelate neighbouring (seed, sample) pairs
  std::vector<float> z(static_cast<size_t>(dims > 0 ? dims : 0));
  for (size_t i = 0; i < z.size(); i += 2) {
    const double radius = std::sqrt(-2.0 * std::log(uniform(state)));
    const double angle = 2.0 * M_PI * uniform(state);
    z[i] = static_cast<float>(radius * std::cos(angle));
    if (i + 1 < z.size()) z[i + 1] = static_cast<float>(radius * std::sin(angle));
  }
  return z;
}

}  // namespace reactgan::runtime
