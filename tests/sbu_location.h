#pragma once
#include <cstdlib>
#include <string>

inline std::string sbu_test_dir() {
  const char* env = std::getenv("REACTGAN_SBU_DIR");
  return env && *env ? env : REACTGAN_DEFAULT_SBU_DIR;
}
