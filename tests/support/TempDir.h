#pragma once
// A fresh, empty folder under the system's temporary folder for one test: unique per process and
// call, so that tests run in parallel never share files.

#include <unistd.h>
#include <filesystem>
#include <fstream>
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

// A file of the given content, named `name`, in a fresh folder of its own; both removed at the end.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& content)
      : dir_(freshTempDir("wirecal-test-file")), path_(dir_ / name) {
    std::ofstream out(path_, std::ios::binary);
    out << content;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::string path() const { return path_.string(); }
  std::string fileName() const { return path_.filename().string(); }

 private:
  std::filesystem::path dir_, path_;
};

}  // namespace wirecal::testing
