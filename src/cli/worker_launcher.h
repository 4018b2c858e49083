#pragma once
// `train --nproc N` on one machine: this process becomes rank 0 of an N-worker data-parallel
// job and starts the other N-1 as copies of itself (the same command line plus --rank,
// --world-size and --master on a free loopback port). Their output is dropped but their
// errors are kept; a failed worker fails the job.
#include <string>
#include <vector>

namespace reactgan::cli {

// The command line this executable was started with (main() records it).
void remember_command_line(int argc, char** argv);

class LocalWorkers {
 public:
  // Starts workers 1..count-1; master receives "127.0.0.1:PORT" for rank 0 to serve.
  LocalWorkers(int count, std::string& master);
  // Waits for them; throws InputError naming the ones that failed.
  void wait();
  // Stops the ones still running (rank 0 failed).
  ~LocalWorkers();

 private:
  std::vector<int> pids_;
};

}  // namespace reactgan::cli
