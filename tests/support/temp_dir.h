#pragma once
// A fresh temporary directory per object, removed with it: for tests that write files.

#include <unistd.h>

#include <filesystem>
#include <string>

namespace test_support {

class TempDir {
 public:
  /// Creates (empty) <system temp>/holowalk_<tag>_test_<pid>_<n>, n counting the objects made.
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("holowalk_" + tag + "_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(++counter));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path of a file `name` in the directory.
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace test_support
