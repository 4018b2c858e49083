#include "model/train/compute_threads.h"

#include <torch/torch.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace reactgan {

int default_compute_threads() {
  if (const char* omp = std::getenv("OMP_NUM_THREADS")) {
    char* end = nullptr;
    const long threads = std::strtol(omp, &end, 10);
    if (end != omp && *end == '\0' && threads > 0 && threads <= 4096)
      return static_cast<int>(threads);
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void set_compute_threads(int threads) {
  torch::set_num_threads(threads > 0 ? threads : default_compute_threads());
}

int compute_threads() { return torch::get_num_threads(); }

std::string blas_library() {
  void* sgemm = dlsym(RTLD_DEFAULT, "sgemm_");
  Dl_info info{};
  if (!sgemm || !dladdr(sgemm, &info) || !info.dli_fname) return "unknown";
  return std::filesystem::path(info.dli_fname).filename().string();
}

}  // namespace reactgan
