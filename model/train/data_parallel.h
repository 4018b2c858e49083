#pragma once
// Data-parallel training over processes and machines: LibTorch's c10d with Gloo (CPU) over
// a TCPStore rendezvous at rank 0. No torch in this header (the CLI includes it).
#include <string>

namespace reactgan {

struct DataParallelOptions {
  int rank = 0;                            // this worker, 0..world_size-1
  int world_size = 1;                      // workers in the job; 1: no data parallelism
  std::string master = "127.0.0.1:29500";  // HOST:PORT where rank 0 serves the rendezvous
  bool enabled() const { return world_size > 1; }
  bool writes_files() const { return rank == 0; }  // checkpoints, models, progress
};

// "HOST:PORT" split; throws InputError naming --master for anything else.
void parse_master(const std::string& master, std::string& host, int& port);

}  // namespace reactgan
