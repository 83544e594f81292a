// Time-lapse frames: numbering, one frame per interval, files on disk.
#include "render/frame_writer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/png_io.h"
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

}  // namespace
}  // namespace strata::render
