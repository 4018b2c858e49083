#include "model/runtime/small_gemm.h"

#include <Eigen/Core>
#include <algorithm>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define REACTGAN_AVX512_KERNEL 1
#endif

namespace reactgan::fused {

namespace {

constexpr int64_t kPanel = PackedMatrix::kPanelWidth;

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Stride = Eigen::OuterStride<>;

// Eigen's product, one panel at a time: the reference the AVX-512 kernel must equal, and
// the path on CPUs without it.
void portable_gemm(const float* a, int64_t lda, int64_t m, const PackedMatrix& b, float* c,
                   int64_t ldc, Start start, const float* bias) {
  const Eigen::Map<const RowMatrix, 0, Stride> left(a, m, b.rows(), Stride(lda));
  for (int64_t j = 0; j < b.columns(); j += kPanel) {
    const int64_t width = std::min(kPanel, b.columns() - j);
    const Eigen::Map<const RowMatrix, 0, Stride> right(b.panel(j / kPanel), b.rows(), width,
                                                       Stride(kPanel));
    Eigen::Map<RowMatrix, 0, Stride> out(c + j, m, width, Stride(ldc));
    if (start == Start::zero) out.setZero();
    if (start == Start::bias) out.rowwise() = Eigen::Map<const Eigen::RowVectorXf>(bias + j, width);
    out.noalias() += left * right;
  }
}

#ifdef REACTGAN_AVX512_KERNEL

// A tile of MR rows x NV vectors of 16 columns, its accumulators in registers for all of
// K. GCC keeps the accumulator array in registers only when every loop over it is
// unrolled, hence the pragmas.
template <int MR, int NV>
__attribute__((target("avx512f"))) void tile_kernel(int64_t k_size, const float* a, int64_t lda,
                                                    const float* panel, float* c, int64_t ldc,
                                                    __mmask16 last, Start start,
                                                    const float* bias) {
  __m512 acc[MR][NV];
#pragma GCC unroll 8
  for (int i = 0; i < MR; ++i)
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) {
      const __mmask16 mask = v == NV - 1 ? last : 0xFFFF;
      if (start == Start::accumulate)
        acc[i][v] = _mm512_maskz_loadu_ps(mask, c + i * ldc + 16 * v);
      else if (start == Start::bias)
        acc[i][v] = _mm512_maskz_loadu_ps(mask, bias + 16 * v);
      else
        acc[i][v] = _mm512_setzero_ps();
    }
  for (int64_t k = 0; k < k_size; ++k) {
    __m512 row[NV];  // the panel is zero padded: whole vectors may be read
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v) row[v] = _mm512_loadu_ps(panel + k * kPanel + 16 * v);
#pragma GCC unroll 8
    for (int i = 0; i < MR; ++i) {
      const __m512 left = _mm512_set1_ps(a[i * lda + k]);
#pragma GCC unroll 4
      for (int v = 0; v < NV; ++v) acc[i][v] = _mm512_fmadd_ps(left, row[v], acc[i][v]);
    }
  }
#pragma GCC unroll 8
  for (int i = 0; i < MR; ++i)
#pragma GCC unroll 4
    for (int v = 0; v < NV; ++v)
      _mm512_mask_storeu_ps(c + i * ldc + 16 * v, v == NV - 1 ? last : 0xFFFF, acc[i][v]);
}

using TileKernel = void (*)(int64_t, const float*, int64_t, const float*, float*, int64_t,
                            __mmask16, Start, const float*);
constexpr int kMaxRows = 6;  // 6 x 4 accumulators + 4 panel vectors + 1 broadcast: 29 of 32

template <int MR>
TileKernel kernel_for_vectors(int64_t vectors) {
  switch (vectors) {
    case 1:
      return tile_kernel<MR, 1>;
    case 2:
      return tile_kernel<MR, 2>;
    case 3:
      return tile_kernel<MR, 3>;
    default:
      return tile_kernel<MR, 4>;
  }
}

TileKernel kernel_for(int64_t rows, int64_t vectors) {
  switch (rows) {
    case 1:
      return kernel_for_vectors<1>(vectors);
    case 2:
      return kernel_for_vectors<2>(vectors);
    case 3:
      return kernel_for_vectors<3>(vectors);
    case 4:
      return kernel_for_vectors<4>(vectors);
    case 5:
      return kernel_for_vectors<5>(vectors);
    default:
      return kernel_for_vectors<kMaxRows>(vectors);
  }
}

void avx512_gemm(const float* a, int64_t lda, int64_t m, const PackedMatrix& b, float* c,
                 int64_t ldc, Start start, const float* bias) {
  for (int64_t j = 0; j < b.columns(); j += kPanel) {
    const int64_t width = std::min(kPanel, b.columns() - j);
    const int64_t vectors = (width + 15) / 16, in_last = width - 16 * (vectors - 1);
    const __mmask16 last = static_cast<__mmask16>((1u << in_last) - 1);
    for (int64_t i = 0; i < m; i += kMaxRows) {
      const int64_t rows = std::min<int64_t>(kMaxRows, m - i);
      kernel_for(rows, vectors)(b.rows(), a + i * lda, lda, b.panel(j / kPanel), c + i * ldc + j,
                                ldc, last, start, bias ? bias + j : nullptr);
    }
  }
}

#endif

}  // namespace

PackedMatrix::PackedMatrix(const float* data, int64_t rows, int64_t columns, int64_t row_stride,
                           int64_t column_stride)
    : rows_(rows), columns_(columns) {
  const int64_t panels = (columns + kPanel - 1) / kPanel;
  panels_.assign(static_cast<size_t>(panels * rows * kPanel), 0.0f);
  for (int64_t p = 0; p < panels; ++p)
    for (int64_t k = 0; k < rows; ++k) {
      float* out = panels_.data() + (p * rows + k) * kPanel;
      for (int64_t n = p * kPanel; n < std::min(columns, (p + 1) * kPanel); ++n)
        out[n - p * kPanel] = data[k * row_stride + n * column_stride];
    }
}

bool small_gemm_vectorised() {
#ifdef REACTGAN_AVX512_KERNEL
  static const bool has_avx512 = __builtin_cpu_supports("avx512f");
  return has_avx512;
#else
  return false;
#endif
}

void small_gemm(const float* a, int64_t lda, int64_t m, const PackedMatrix& b, float* c,
                int64_t ldc, Start start, const float* bias, GemmPath path) {
  if (m <= 0 || b.columns() == 0) return;
#ifdef REACTGAN_AVX512_KERNEL
  if (path == GemmPath::fastest && small_gemm_vectorised())
    return avx512_gemm(a, lda, m, b, c, ldc, start, bias);
#endif
  portable_gemm(a, lda, m, b, c, ldc, start, bias);
}

}  // namespace reactgan::fused
