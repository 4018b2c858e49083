#pragma once
// A seeded random source whose sequence is the same on every platform and standard
// library (std::normal_distribution is not), so a seed names one synthetic dataset.
#include <cmath>
#include <cstdint>
#include <string_view>

namespace reactgan {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}

  // SplitMix64: tiny, fast and statistically sound for procedural content.
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  float uniform(float low, float high) {
    return low + (high - low) * static_cast<float>(uniform());
  }
  int integer(int low, int high) {  // inclusive
    return low + static_cast<int>(next() % static_cast<uint64_t>(high - low + 1));
  }
  float normal(float sigma) {  // Box-Muller
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    return sigma *
           static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
  }

 private:
  uint64_t state_;
};

// Combines a seed with labels into an independent stream's seed (FNV-1a over the text),
// so one sequence does not change when others are added or removed.
inline uint64_t derive_seed(uint64_t seed, std::string_view label) {
  uint64_t hash = 1469598103934665603ull ^ seed;
  for (char c : label) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return Random(hash).next();
}

}  // namespace reactgan
