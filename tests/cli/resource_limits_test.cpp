// Resource limits of `strata erode` (issue 18): --max-memory refuses a scene that needs more
// before anything is allocated or written; a write that fails part-way (a file-size limit, as
// a full disk does) exits non-zero naming the file and leaves the previous output of that name
// as it was, with no temporary file beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "tests/cli/run_strata.h"
#include "tests/common/file_tree.h"

namespace strata::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = "--preset coastal-arch --set sim.spacing=0.8 --set sim.duration=0.5";

fs::path Scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("strata_cli_limits_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

using test::FileTree;
using test::ReadBytes;

TEST(CliLimits, MaxMemoryBelowThePlanIsRefusedWithTheFiguresAndNothingWritten) {
    const fs::path out = Scratch("memory") / "out";
    RunResult r = RunStrata("-q erode " + kScene + " --max-memory 200K " + out.string());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_TRUE(Contains(r.output, " MiB of host memory, 0.2 MiB allowed (--max-memory)"))
        << r.output;
    EXPECT_TRUE(Contains(r.output, "The finest spacing that fits is")) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a refused run made its output folder";
    r = RunStrata("-q erode " + kScene + " --no-dissolution --max-memory 1.5G " + out.string());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* bad : {"12X", "0", "-1G", "G", "1e999", "nan"}) {
        r = RunStrata("-q erode " + kScene + " --max-memory=" + bad + " " + out.string());
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.output;
        EXPECT_TRUE(Contains(r.output, "--max-memory")) << bad << ": " << r.output;
    }
}

TEST(CliLimits, AWriteThatFailsPartWayNamesTheFileAndKeepsThePreviousOne) {
    const fs::path base = Scratch("write");
    const fs::path out = base / "out";
    RunResult r = RunStrata("-q erode " + kScene + " " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_GT(fs::file_size(out / "heightmap.tif"), 1024u);
    ASSERT_GT(fs::file_size(out / "solid.vdb"), 64u * 1024u);
    // File-size limits (RLIMIT_FSIZE) that the first output to outgrow is: the heightmap
    // (GDAL, ~1.6 KiB, written first) at 1 KiB; the solid (OpenVDB, ~140 KiB, after the
    // heightmaps and masks of < 2 KiB each) at 32 KiB.
    for (const auto& [limit, name] :
         {std::pair<rlim_t, std::string>{1024, "heightmap.tif"}, {32 * 1024, "solid.vdb"}}) {
        SCOPED_TRACE(name);
        std::ofstream(out / name, std::ios::binary | std::ios::trunc) << "the previous " << name;
        const auto before = FileTree(out);
        const std::string log = (base / "limited.log").string();
        const pid_t pid =
            SpawnStrata({"-q", "erode", "--preset", "coastal-arch", "--set", "sim.spacing=0.8",
                         "--set", "sim.duration=0.5", out.string()},
                        log, limit);
        ASSERT_GT(pid, 0);
        const int code = WaitStrata(pid);
        const std::string said = ReadBytes(log);
        EXPECT_EQ(code, 1) << said;
        EXPECT_TRUE(Contains(said, "strata: error: " + (out / name).string() + ": ")) << said;
        const auto after = FileTree(out);
        EXPECT_EQ(after.at(name), "the previous " + name) << "the failed write replaced it";
        for (const auto& [file, bytes] : after) {
            EXPECT_TRUE(before.count(file)) << file << ": a file the failed run left behind";
            EXPECT_EQ(file.find(".tmp-"), std::string::npos) << file;
        }
        std::cout << "[ limited ] " << limit << " bytes: " << said;
    }
}

}  // namespace
}  // namespace strata::test
