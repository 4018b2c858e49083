#pragma once
// How many threads LibTorch (and the fused recurrences' batch shards) use in this process.
// LibTorch's own default is the number of physical cores it detects, which a VM may give as
// 1: training on this project's 2-vCPU machines ran on one core. No LibTorch in this header.

#include <string>

namespace reactgan {

// OMP_NUM_THREADS when it is set to a positive number (train --nproc shares the cores out
// among its workers that way), else every logical CPU.
int default_compute_threads();
// threads <= 0: default_compute_threads().
void set_compute_threads(int threads);
int compute_threads();
// The file of the shared library whose sgemm_ this process calls (LibTorch's GEMMs on CPU),
// e.g. "libopenblas.so.0"; "unknown" when none is found. ATLAS there is 4x slower.
std::string blas_library();

}  // namespace reactgan
