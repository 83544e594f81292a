// Replays the fuzz seed corpus and every kept regression input through the fuzz entry points in
// the regular build, so that a CI without clang still checks each bug the fuzzers found.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "src/checkpoint/checkpoint_file.h"
#include "tests/fuzz/fuzz_entries.h"

namespace strata::fuzz {
namespace {

namespace fs = std::filesystem;

/// The files of tests/fuzz/DIR/TARGET, sorted.
std::vector<fs::path> Inputs(const std::string& dir, const std::string& target) {
    std::vector<fs::path> files;
    const fs::path root = fs::path(STRATA_FUZZ_DIR) / dir / target;
    if (!fs::is_directory(root)) return files;
    for (const fs::directory_entry& e : fs::directory_iterator(root))
        if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string Contents(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// Feeds every input of the target to `entry`; nothing but a return is expected.
void Replay(const std::string& dir, const std::string& target, void (*entry)(std::string_view)) {
    const std::vector<fs::path> files = Inputs(dir, target);
    if (dir == "corpus") {
        EXPECT_FALSE(files.empty()) << "no seed corpus for " << target;
    }
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.string());
        EXPECT_NO_THROW(entry(Contents(file)));
    }
}

TEST(FuzzReplay, PresetCorpusAndRegressions) {
    Replay("corpus", "preset", FuzzPreset);
    Replay("regressions", "preset", FuzzPreset);
}

TEST(FuzzReplay, OverrideCorpusAndRegressions) {
    Replay("corpus", "override", FuzzOverride);
    Replay("regressions", "override", FuzzOverride);
}

TEST(FuzzReplay, RawCorpusAndRegressions) {
    Replay("corpus", "raw", FuzzRaw);
    Replay("regressions", "raw", FuzzRaw);
}

TEST(FuzzReplay, CheckpointCorpusAndRegressions) {
    Replay("corpus", "checkpoint", FuzzCheckpoint);
    Replay("regressions", "checkpoint", FuzzCheckpoint);
}

// Restamped for this build, the seeds of whole checkpoints decode: the fuzzer's mutations start
// past the version check, whatever commit it was built from.
TEST(FuzzReplay, CheckpointSeedsReachPastTheVersionCheck) {
    for (const char* seed : {"wcsph", "dfsph"}) {
        const fs::path file = fs::path(STRATA_FUZZ_DIR) / "corpus/checkpoint" / seed;
        EXPECT_NO_THROW(DecodeCheckpoint(FuzzedCheckpointFile(Contents(file)), file.string()));
    }
}

#ifdef STRATA_FUZZ_GDAL
TEST(FuzzReplay, GdalCorpusAndRegressions) {
    Replay("corpus", "gdal", FuzzGdal);
    Replay("regressions", "gdal", FuzzGdal);
}
#endif

}  // namespace
}  // namespace strata::fuzz
