#include "retarget/internal/isolated_call.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace reactgan {

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

bool write_all(int fd, const std::string& bytes) {
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The child: limit its memory, run work, send 'K' and the bytes (or 'E' and a message).
[[noreturn]] void child(int fd, const std::function<std::string()>& work, size_t limit) {
  if (!kSanitized) {
    const rlimit memory{limit, limit};
    ::setrlimit(RLIMIT_AS, &memory);
  }
  std::string reply;
  try {
    reply = "K" + work();
  } catch (const std::exception& error) {
    reply = std::string("E") + error.what();
  } catch (...) {
    reply = "Eunknown error";
  }
  _exit(write_all(fd, reply) ? 0 : 1);  // no atexit handlers, no destructors of the parent's
}

std::string ending(int status) {
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           ::strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

}  // namespace

IsolatedResult run_isolated(const std::function<std::string()>& work, size_t address_space_bytes) {
  IsolatedResult result;
  int fds[2];
  const pid_t pid = ::pipe(fds) == 0 ? ::fork() : -1;
  if (pid < 0) {  // no child to be had: run here
    result.output = work();
    result.completed = true;
    return result;
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], work, address_space_bytes);
  }
  ::close(fds[1]);
  std::string reply;
  char buffer[1 << 16];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    reply.append(buffer, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !reply.empty() && reply[0] == 'K') {
    result.completed = true;
    result.output = reply.substr(1);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !reply.empty()) {
    result.threw = true;
    result.failure = reply.substr(1);
  } else {
    result.failure = ending(status);
  }
  return result;
}

}  // namespace reactgan
