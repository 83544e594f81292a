// Time-lapse frames: numbering, one frame per interval, files on disk, and the writer's state
// (a resumed run's writer goes on as the interrupted one would have).
#include "render/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/png_io.h"
#include "tests/common/expect_error.h"
#include "tests/common/file_tree.h"
#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace strata::render {
namespace {

TEST(RenderTimeLapse, FramePathIsNumbered) {
    EXPECT_EQ(TimeLapseWriter::FramePath("out/frames", 12), "out/frames/frame_00012.png");
}

TEST(RenderTimeLapse, WritesOneFramePerInterval) {
    const std::string dir = testing::OutputPath("timelapse");
    std::filesystem::remove_all(dir);
    RenderOptions options;
    options.width = 64;
    options.height = 48;
    TimeLapseWriter writer(dir, options, 10.0);
    const Heightfield before = testing::MesaTerrain();
    const Heightfield after = testing::MesaTerrain(25.0);
    std::vector<std::string> written;
    for (double t : {0.0, 4.0, 10.0, 15.0, 21.0}) {
        if (auto path = writer.Update(t, t < 12.0 ? before : after)) written.push_back(*path);
    }
    ASSERT_EQ(written.size(), 3u);
    EXPECT_EQ(written[2], TimeLapseWriter::FramePath(dir, 2));
    EXPECT_EQ(writer.NextFrame(), 3);
    for (const std::string& path : written) {
        const Image frame = ReadPng(path);
        EXPECT_EQ(frame.width, 64);
        EXPECT_EQ(frame.height, 48);
    }
    EXPECT_FALSE(ReadPng(written[0]) == ReadPng(written[2]));  // the terrain changed
}

std::filesystem::path EmptyDir(const std::string& name) {
    const std::filesystem::path dir = testing::OutputPath(name);
    std::filesystem::remove_all(dir);
    return dir;
}

TEST(RenderTimeLapse, ARestoredWriterWritesTheFramesTheFirstWouldHave) {
    RenderOptions options;
    options.width = 64;
    options.height = 48;
    const std::filesystem::path dirA = EmptyDir("timelapse_a"), dirB = EmptyDir("timelapse_b");
    TimeLapseWriter first(dirA.string(), options, 10.0);
    const Heightfield before = testing::MesaTerrain();
    ASSERT_TRUE(first.Update(0.0, before));
    ASSERT_TRUE(first.Update(10.0, testing::MesaTerrain(25.0)));
    const std::string state = first.SaveState();

    TimeLapseWriter second(dirB.string(), options, 10.0);
    // The temporary file of a frame whose writing a kill interrupted.
    std::ofstream(dirB / "frame_00002.tmp-0000abcd00000000.png") << "half a frame";
    second.RestoreState(state, "run.ck");
    EXPECT_EQ(second.NextFrame(), 2);
    EXPECT_FALSE(second.Due(19.0));
    EXPECT_TRUE(second.Due(20.0));
    EXPECT_EQ(second.SaveState(), state);
    // A lower terrain: framed, skirted and coloured by itself it would look otherwise.
    Heightfield lower = before;
    for (float& z : lower.z) z *= 0.5f;
    const auto a = first.Update(21.0, lower), b = second.Update(21.0, lower);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(*b, TimeLapseWriter::FramePath(dirB.string(), 2));
    EXPECT_TRUE(test::ReadBytes(*a) == test::ReadBytes(*b)) << "frame 2 differs";
    TimeLapseWriter fresh(EmptyDir("timelapse_c").string(), options, 10.0);
    EXPECT_FALSE(test::ReadBytes(*fresh.Update(21.0, lower)) == test::ReadBytes(*a))
        << "the first frame's framing made no difference: the test checks nothing";
    EXPECT_EQ(test::FileTree(dirB).size(), 1u) << "the temporary file was left";
}

TEST(RenderTimeLapse, StatesThatAreNoneAreRefusedNamingTheSource) {
    TimeLapseWriter writer(EmptyDir("timelapse_bad").string(), RenderOptions{}, 1.0);
    for (const char* bad :
         {"", "next_time=1\n", "next_time=x\nnext_frame=1\n", "next_time=1\nnext_frame=1",
          "next_time=1\nnext_frame=1 2\n", "next_time=1\nnext_frame=1\nfirst_frame=1 2\n",
          "next_time=1\nnext_frame=1\nother=1\n", "next_time=nan\nnext_frame=1\n",
          "next_time=1\nnext_frame=-1\n"})
        test::ExpectError([&] { writer.RestoreState(bad, "run.ck"); }, "run.ck",
                          "malformed time-lapse frame state");
    writer.RestoreState("next_time=2.5\nnext_frame=3\n", "run.ck");
    EXPECT_EQ(writer.NextFrame(), 3);
    EXPECT_FALSE(writer.Due(2.4));
}

}  // namespace
}  // namespace strata::render
