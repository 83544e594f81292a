// Test helper: a per-test temporary directory, removed with its contents.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace strata::test {

/// A fresh directory under std::filesystem::temp_directory_path(), named after the process and
/// the running test, removed with its contents.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    /// The path of `name` inside the directory.
    std::string File(const std::string& name) const { return (path_ / name).string(); }
    /// The names of the files in the directory, sorted.
    std::vector<std::string> Names() const;

  private:
    std::filesystem::path path_;
};

}  // namespace strata::test
