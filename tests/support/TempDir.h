#pragma once
// A fresh, empty folder under the system's temporary folder for one test: unique per process and
// call, so that tests run in parallel never share files.

#include <unistd.h>
#include <filesystem>
#include <string>

namespace wirecal::testing {

inline std::filesystem::path freshTempDir(const std::string& prefix) {
  static int n = 0;
  const auto d = std::filesystem::temp_directory_path() /
                 (prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(n++));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace wirecal::testing
