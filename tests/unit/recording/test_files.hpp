#pragma once
// A fresh path per test under the temp directory, removed (with SQLite's -wal and -shm files) at scope exit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace gnc::recording::test {

class TempPath {
 public:
  explicit TempPath(const std::string& suffix = ".db3") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = (std::filesystem::temp_directory_path() /
             ("gnc-recording-" + std::to_string(::getpid()) + "-" + info->name() + suffix)).string();
    remove();
  }
  ~TempPath() { remove(); }
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  const std::string& str() const { return path_; }

 private:
  void remove() {
    for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(path_ + ext);
  }
  std::string path_;
};

}  // namespace gnc::recording::test
