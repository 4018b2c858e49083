#pragma once
// Gradients through saturated gates reach denormal magnitudes (below 1.2e-38), and each
// instruction on a denormal operand takes a microcode assist of ~100 cycles: on SBU they
// doubled the training epoch. Within this guard the thread treats them as zero (the SSE
// control register's flush-to-zero and denormals-are-zero bits, as PyTorch's
// set_flush_denormal sets them), and the thread's own setting comes back after it.
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace reactgan {

class FlushDenormals {
 public:
#if defined(__x86_64__)
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero); }
  ~FlushDenormals() { _mm_setcsr(saved_); }

 private:
  static constexpr unsigned kFlushToZero = 0x8000, kDenormalsAreZero = 0x0040;
  unsigned saved_;
#endif
 public:
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;
};

}  // namespace reactgan
