#include "src/cli/worker_launcher.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "core/error.h"

namespace reactgan::cli {

namespace {

std::vector<std::string>& command_line() {
  static std::vector<std::string> arguments;
  return arguments;
}

// A port on loopback nobody listens on now (the kernel's choice).
int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    if (fd >= 0) close(fd);
    throw InputError(std::string("--nproc: no free port on 127.0.0.1 (") + std::strerror(errno) +
                     ")");
  }
  const int port = ntohs(address.sin_port);
  close(fd);
  return port;
}

// This command line without --nproc, with this worker's place in the job.
std::vector<std::string> worker_arguments(int rank, int count, const std::string& master) {
  std::vector<std::string> out;
  const std::vector<std::string>& given = command_line();
  for (size_t i = 1; i < given.size(); ++i) {
    if (given[i] == "--nproc") {
      ++i;  // and its value
      continue;
    }
    if (given[i].rfind("--nproc=", 0) == 0) continue;
    out.push_back(given[i]);
  }
  out.insert(out.end(), {"--rank", std::to_string(rank), "--world-size", std::to_string(count),
                         "--master", master});
  return out;
}

}  // namespace

void remember_command_line(int argc, char** argv) { command_line().assign(argv, argv + argc); }

LocalWorkers::LocalWorkers(int count, std::string& master) {
  master = "127.0.0.1:" + std::to_string(free_loopback_port());
  // The cores shared out: N workers with every core's worth of threads each would
  // oversubscribe the machine (set before rank 0's first LibTorch op, and inherited).
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::string threads = std::to_string(std::max(1u, cores / static_cast<unsigned>(count)));
  setenv("OMP_NUM_THREADS", threads.c_str(), 0);
  std::error_code error;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", error).string();
  if (error) throw InputError("--nproc: cannot find this executable to start workers");
  for (int rank = 1; rank < count; ++rank) {
    std::vector<std::string> arguments = worker_arguments(rank, count, master);
    arguments.insert(arguments.begin(), self);
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid < 0)
      throw InputError(std::string("--nproc: cannot start a worker: ") + std::strerror(errno));
    if (pid == 0) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, STDOUT_FILENO);  // rank 0 alone reports progress
      execv(self.c_str(), argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
}

void LocalWorkers::wait() {
  std::string failed;
  for (size_t i = 0; i < pids_.size(); ++i) {  // pids_[i] is rank i + 1
    int status = 0;
    waitpid(pids_[i], &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      failed += (failed.empty() ? "" : ", ") + std::to_string(i + 1);
    pids_[i] = -1;
  }
  if (!failed.empty())
    throw InputError("--nproc: worker rank " + failed + " failed (its error is above)");
}

LocalWorkers::~LocalWorkers() {
  for (int pid : pids_)
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
}

}  // namespace reactgan::cli
