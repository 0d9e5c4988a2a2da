#pragma once
// A fresh temporary directory per test, removed with everything in it at the end.

#include <cstdlib>
#include <filesystem>
#include <string>

namespace evoball::io {

/// Creates /tmp/evoball-io-XXXXXX; removes it recursively on destruction.
class TestDir {
 public:
  TestDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "evoball-io-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data()) ? pattern : std::string();
  }
  ~TestDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;
  /// The directory.
  const std::string& path() const { return path_; }
  /// path()/name.
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace evoball::io
