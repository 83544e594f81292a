// Test helpers: a file's bytes, and every file under a directory with its bytes (to compare
// whole output trees bit for bit).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

namespace strata::test {

inline std::string ReadBytes(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

/// Every regular file under `dir`, by path relative to it, with its bytes.
inline std::map<std::string, std::string> FileTree(const std::filesystem::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            files[std::filesystem::relative(e.path(), dir).string()] = ReadBytes(e.path());
    return files;
}

}  // namespace strata::test
