// Tests for AtomicOutput (temp + rename, sidecars, cleanup) and RefuseToOverwriteInput.
#include "src/terrain/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/error.h"
#include "test_rasters.h"

namespace strata {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using Names = std::vector<std::string>;

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string ReadText(const std::string& path) {
    std::ostringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
}

TEST(AtomicOutput, TempIsBesideTargetWithSameExtensionAndCommitReplacesTarget) {
    TempDir dir;
    const std::string target = dir.File("dem.tif");
    WriteText(target, "old");
    AtomicOutput out(target);
    EXPECT_EQ(fs::path(out.TempPath()).parent_path(), fs::path(target).parent_path());
    EXPECT_EQ(fs::path(out.TempPath()).extension(), ".tif");
    EXPECT_NE(out.TempPath(), target);
    WriteText(out.TempPath(), "new");
    EXPECT_EQ(ReadText(target), "old");  // untouched until Commit()
    out.Commit();
    EXPECT_EQ(ReadText(target), "new");
    EXPECT_EQ(dir.Names(), (Names{"dem.tif"}));
}

TEST(AtomicOutput, SidecarsNamedAfterTheTempFileAreRenamedWithIt) {
    TempDir dir;
    AtomicOutput out(dir.File("dem.png"));
    WriteText(out.TempPath(), "png");
    WriteText(out.TempPath() + ".aux.xml", "aux");
    const fs::path temp(out.TempPath());
    WriteText((temp.parent_path() / temp.stem()).string() + ".wld", "wld");
    out.Commit();
    EXPECT_EQ(dir.Names(), (Names{"dem.png", "dem.png.aux.xml", "dem.wld"}));
    EXPECT_EQ(ReadText(dir.File("dem.wld")), "wld");
}

TEST(AtomicOutput, UncommittedTempAndSidecarsAreRemovedAndTargetKept) {
    TempDir dir;
    const std::string target = dir.File("dem.tif");
    WriteText(target, "old");
    {
        AtomicOutput out(target);
        WriteText(out.TempPath(), "partial");
        WriteText(out.TempPath() + ".aux.xml", "aux");
    }
    EXPECT_EQ(dir.Names(), (Names{"dem.tif"}));
    EXPECT_EQ(ReadText(target), "old");
}

TEST(AtomicOutput, CommitWithoutContentThrowsAndLeavesNothing) {
    TempDir dir;
    AtomicOutput out(dir.File("dem.tif"));
    EXPECT_THROW(out.Commit(), Error);
    EXPECT_TRUE(dir.Names().empty());
}

TEST(AtomicOutput, MissingDirectoryIsAnErrorNamingTheTarget) {
    TempDir dir;
    const std::string target = dir.File("no/such/dir/dem.tif");
    try {
        AtomicOutput out(target);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), target);
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
}

TEST(RefuseToOverwriteInput, SameFileUnderAnyNameIsRefused) {
    TempDir dir;
    const std::string input = dir.File("in.tif");
    WriteText(input, "input");
    fs::create_directories(dir.File("sub"));
    fs::create_hard_link(input, dir.File("hard.tif"));
    fs::create_symlink(input, dir.File("link.tif"));
    for (const std::string& alias : {input, dir.File("./in.tif"), dir.File("sub/../in.tif"),
                                     dir.File("hard.tif"), dir.File("link.tif")}) {
        try {
            RefuseToOverwriteInput(alias, input);
            ADD_FAILURE() << alias << " was not refused";
        } catch (const Error& e) {
            EXPECT_EQ(e.where(), alias);
            EXPECT_NE(std::string(e.what()).find("refusing to overwrite"), std::string::npos);
        }
    }
}

TEST(RefuseToOverwriteInput, OtherFilesNewFilesAndNoInputAreAllowed) {
    TempDir dir;
    const std::string input = dir.File("in.tif");
    WriteText(input, "input");
    WriteText(dir.File("other.tif"), "other");
    EXPECT_NO_THROW(RefuseToOverwriteInput(dir.File("other.tif"), input));
    EXPECT_NO_THROW(RefuseToOverwriteInput(dir.File("new.tif"), input));
    EXPECT_NO_THROW(RefuseToOverwriteInput(input, ""));
}

}  // namespace
}  // namespace strata
