#pragma once
// A prior on when B attends to A (config's attention_prior, sigma in frames at the model's
// frame rate): decoder step t's energy for A's frame s gains -(s - t)^2 / (2 sigma^2)
// before the softmax, so B's frame t looks first at what A does around frame t, and the
// learnt energies move it from there (the paper's attention alone came out flat on SBU:
// every step weighted the same few frames). 0: no prior, the paper's attention. Shared by
// the LibTorch modules, the fused decoder, the Eigen runtime and the streaming reactor.
namespace reactgan {

inline float attention_prior_energy(long s, long t, float sigma) {
  if (sigma <= 0) return 0.0f;
  const float d = static_cast<float>(s - t);
  return -d * d / (2.0f * sigma * sigma);
}

}  // namespace reactgan
