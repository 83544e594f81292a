// Atomic output files: temporary name beside the target, rename on commit, cleanup otherwise.
#include "src/common/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "src/common/error.h"

namespace strata {

namespace fs = std::filesystem;

namespace {

/// Files in `dir` whose names start with `prefix` (the temporary file and its sidecars).
std::vector<fs::path> FilesStartingWith(const fs::path& dir, const std::string& prefix) {
    std::vector<fs::path> found;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().filename().string().rfind(prefix, 0) == 0) found.push_back(it->path());
    }
    return found;
}

}  // namespace

AtomicOutput::AtomicOutput(std::string target) : target_(std::move(target)) {
    const fs::path path(target_);
    if (path.filename().empty()) throw Error(target_, "output path names no file");
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        throw Error(target_, "output directory '" + dir.string() + "' does not exist");
    }
    dir_ = dir.string();
    targetStem_ = path.stem().string();
    // pid + counter: unique among the writers alive on this machine. Fixed width, so one
    // temporary stem is never a prefix of another. The loop only steps over a stale file left by
    // a killed process whose pid was reused.
    static std::atomic<unsigned> counter{0};
    do {
        char token[17];
        std::snprintf(token, sizeof token, "%08x%08x", static_cast<unsigned>(getpid()),
                      counter.fetch_add(1));
        tempStem_ = targetStem_ + ".tmp-" + token;
        temp_ = (dir / (tempStem_ + path.extension().string())).string();
    } while (!FilesStartingWith(dir, tempStem_).empty());
}

AtomicOutput::~AtomicOutput() {
    if (committed_) return;
    std::error_code ec;
    for (const fs::path& file : FilesStartingWith(dir_, tempStem_)) fs::remove(file, ec);
}

void AtomicOutput::Commit() {
    const fs::path temp(temp_);
    const fs::path dir(dir_);
    std::error_code ec;
    if (!fs::exists(temp, ec)) throw Error(target_, "nothing was written to " + temp_);
    for (const fs::path& file : FilesStartingWith(dir, tempStem_)) {
        if (file == temp) continue;
        const std::string name = file.filename().string();
        fs::rename(file, dir / (targetStem_ + name.substr(tempStem_.size())), ec);
        if (ec) throw Error(target_, "cannot rename " + file.string() + ": " + ec.message());
    }
    fs::rename(temp, fs::path(target_), ec);
    if (ec) throw Error(target_, "cannot rename " + temp_ + " over it: " + ec.message());
    committed_ = true;
}

void WriteFileAtomically(const std::string& path, std::string_view bytes) {
    AtomicOutput out(path);
    {
        std::ofstream f(out.TempPath(), std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), std::streamsize(bytes.size()));
        f.close();
        if (!f) throw Error(path, "cannot write " + out.TempPath());
    }
    out.Commit();
}

void RefuseToOverwriteInput(const std::string& output, const std::string& input) {
    if (input.empty()) return;
    std::error_code outEc, inEc;
    bool same = false;
    if (fs::exists(output, outEc) && fs::exists(input, inEc)) {
        same = fs::equivalent(output, input, outEc) && !outEc;
    } else {
        const fs::path out = fs::weakly_canonical(output, outEc);
        const fs::path in = fs::weakly_canonical(input, inEc);
        same = !outEc && !inEc && out == in;
    }
    if (same) throw Error(output, "refusing to overwrite the input file " + input);
}

}  // namespace strata
