#pragma once
// Products of a few rows (a batch of 16-32 sequences) with a weight matrix, as the fused
// recurrences make them at every frame: C[M, N] = A[M, K] B[K, N]. A BLAS library packs
// both operands on every call, which at M = 32 costs as much as the product (OpenBLAS ran
// these at ~70 GFLOP/s here, 40% of one core). The weights are the same for all frames of
// a step, so they are packed once (PackedMatrix) and every frame's product reads them as
// they are: ~140 GFLOP/s with AVX-512. Torch-free: training's fused recurrences and the
// runtime's forward (a batch of one clip: M = 1, a GEMV) share it.
#include <cstdint>
#include <vector>

namespace reactgan::fused {

// B[K, N] as column panels of kPanelWidth, each K x kPanelWidth contiguous (zero padded).
class PackedMatrix {
 public:
  static constexpr int64_t kPanelWidth = 64;
  PackedMatrix() = default;
  // Element (k, n) of B is data[k * row_stride + n * column_stride]: a transposed matrix
  // is packed by swapping the strides.
  PackedMatrix(const float* data, int64_t rows, int64_t columns, int64_t row_stride,
               int64_t column_stride);
  int64_t rows() const { return rows_; }
  int64_t columns() const { return columns_; }
  const float* panel(int64_t index) const { return panels_.data() + index * rows_ * kPanelWidth; }

 private:
  int64_t rows_ = 0, columns_ = 0;
  std::vector<float> panels_;
};

// Where C's rows start before the product is added.
enum class Start { zero, accumulate, bias };
// The instructions the product runs on: `fastest` is AVX-512 where the CPU has it; tests
// choose `portable` (Eigen) to check the fallback on any machine.
enum class GemmPath { fastest, portable };

// C[M, N] = start + A[M, K] B, with A's and C's rows lda and ldc floats apart; bias (N
// values) is read only with Start::bias.
void small_gemm(const float* a, int64_t lda, int64_t m, const PackedMatrix& b, float* c,
                int64_t ldc, Start start, const float* bias = nullptr,
                GemmPath path = GemmPath::fastest);

// Whether GemmPath::fastest runs the AVX-512 kernel on this CPU.
bool small_gemm_vectorised();

}  // namespace reactgan::fused
