// PNG IO: lossless round trips, atomic replacement leaving no temp files, errors as strata::Error.
#include "render/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "src/common/error.h"
#include "tests/render/golden.h"

namespace strata::render {
namespace {

Image Gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            uint8_t* p = image.Pixel(x, y);
            p[0] = uint8_t(x * 255 / (w - 1));
            p[1] = uint8_t(y * 255 / (h - 1));
            p[2] = uint8_t((x * 7 + y * 13) & 255);
            p[3] = uint8_t(255 - x);
        }
    }
    return image;
}

std::filesystem::path FreshDir(const std::string& name) {
    const std::filesystem::path dir = testing::OutputPath(name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(RenderPng, RgbaRoundTripIsExact) {
    const Image image = Gradient(37, 21);
    const std::string path = (FreshDir("png_rgba") / "a.png").string();
    WritePng(path, image, PngChannels::kRgba);
    EXPECT_TRUE(ReadPng(path) == image);
}

TEST(RenderPng, RgbRoundTripDropsAlphaOnly) {
    Image image = Gradient(16, 9);
    const std::string path = (FreshDir("png_rgb") / "b.png").string();
    WritePng(path, image);
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    EXPECT_TRUE(ReadPng(path) == image);
}

TEST(RenderPng, ReplacesAtomicallyAndLeavesNoTempFiles) {
    const std::filesystem::path dir = FreshDir("png_atomic");
    const std::string path = (dir / "c.png").string();
    WritePng(path, Image(8, 8, {10, 20, 30, 255}));
    WritePng(path, Image(8, 8, {40, 50, 60, 255}));
    EXPECT_EQ(ReadPng(path).Pixel(3, 3)[0], 40);
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++files;
        EXPECT_EQ(entry.path().filename(), "c.png");
    }
    EXPECT_EQ(files, 1);
}

TEST(RenderPng, ErrorsNameTheFile) {
    const std::filesystem::path dir = FreshDir("png_errors");
    const std::string missingDir = (dir / "no_such_dir" / "d.png").string();
    try {
        WritePng(missingDir, Image(2, 2));
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), missingDir);
    }
    const std::string notPng = (dir / "e.png").string();
    std::ofstream(notPng) << "not a png";
    EXPECT_THROW(ReadPng(notPng), Error);
    EXPECT_THROW(ReadPng((dir / "absent.png").string()), Error);
    EXPECT_THROW(WritePng((dir / "f.png").string(), Image()), Error);
}

}  // namespace
}  // namespace strata::render
