// Tests for AtomicOutput (temp + rename, sidecars, cleanup, writers that do not collide),
// WriteFileAtomically and RefuseToOverwriteInput.
#include "src/common/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/error.h"
#include "tests/common/temp_dir.h"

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

TEST(AtomicOutput, TwoWritersOfOnePathInOneProcessDoNotCollide) {
    TempDir dir;
    const std::string target = dir.File("table.csv");
    AtomicOutput first(target);
    AtomicOutput second(target);  // before `first` wrote anything
    ASSERT_NE(first.TempPath(), second.TempPath());
    WriteText(first.TempPath(), "first");
    WriteText(second.TempPath(), "second");
    first.Commit();
    EXPECT_EQ(ReadText(target), "first");
    second.Commit();
    EXPECT_EQ(ReadText(target), "second");
    EXPECT_EQ(dir.Names(), (Names{"table.csv"}));
}

/// Two runs writing one path at once (the case of a fixed "path.tmp" name): each process
/// writes its own temporary file, and the target holds one complete content, never a mix.
TEST(AtomicOutput, TwoProcessesWritingOnePathDoNotCollide) {
    TempDir dir;
    const std::string target = dir.File("table.csv");
    int parentReady[2], childTemp[2];
    ASSERT_EQ(pipe(parentReady), 0);
    ASSERT_EQ(pipe(childTemp), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // the child picks its name while the parent's temp file is not there yet
        char ready;
        if (read(parentReady[0], &ready, 1) != 1) _exit(2);
        AtomicOutput out(target);
        WriteText(out.TempPath(), "child");
        const std::string temp = out.TempPath() + "\n";
        if (write(childTemp[1], temp.data(), temp.size()) != ssize_t(temp.size())) _exit(3);
        out.Commit();
        _exit(0);
    }
    AtomicOutput out(target);
    ASSERT_EQ(write(parentReady[1], "r", 1), 1);
    std::string childPath;
    for (char c; read(childTemp[0], &c, 1) == 1 && c != '\n';) childPath += c;
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    EXPECT_NE(childPath, out.TempPath());
    EXPECT_EQ(ReadText(target), "child");
    WriteText(out.TempPath(), "parent");
    out.Commit();
    EXPECT_EQ(ReadText(target), "parent");
    EXPECT_EQ(dir.Names(), (Names{"table.csv"}));
    for (int fd : {parentReady[0], parentReady[1], childTemp[0], childTemp[1]}) close(fd);
}

TEST(WriteFileAtomically, WritesTheBytesAndLeavesNoTempFile) {
    TempDir dir;
    const std::string target = dir.File("run.r32");
    const std::string bytes("a\0b\n", 4);  // binary: the NUL and newline survive
    WriteFileAtomically(target, bytes);
    EXPECT_EQ(ReadText(target), bytes);
    EXPECT_EQ(dir.Names(), (Names{"run.r32"}));
    EXPECT_THROW(WriteFileAtomically(dir.File("no/such/dir/x"), "x"), Error);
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
