#pragma once
// Runs third-party parsing in a child process: Debian's Assimp aborts on some malformed
// files (an ai_assert in its FBX converter) and allocates without bound on others (23 GB for
// 14 stray bytes in a Collada index list), which would kill reactgan, or the Blender that
// loaded its Python module. In a child, a crash or a runaway allocation ends only the child.
#include <functional>
#include <string>

namespace reactgan {

struct IsolatedResult {
  bool completed = false;  // work returned: output holds its bytes
  bool threw = false;      // work threw: failure holds its message
  std::string output;
  std::string failure;  // else how the child ended ("killed by signal 6 (Aborted)", ...)
};

// work runs in a forked child limited to address_space_bytes of memory (no limit under
// AddressSanitizer, which reserves terabytes); what it returns comes back through a pipe.
// Where fork is impossible, work runs here.
IsolatedResult run_isolated(const std::function<std::string()>& work, size_t address_space_bytes);

}  // namespace reactgan
