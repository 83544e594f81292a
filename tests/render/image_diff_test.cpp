// The golden comparison itself: passes for identical/noisy images, fails for shifts and recolours.
#include "render/image_diff.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "render/png_io.h"
#include "render/views.h"
#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace strata::render {
namespace {

// The mesa golden (or the same render, before the goldens are first blessed).
const Image& Golden() {
    static const Image image = [] {
        const std::string path = testing::GoldenPath("mesa_strata_orbit");
        if (std::filesystem::exists(path) && !testing::Blessing()) return ReadPng(path);
        RenderOptions options;
        options.width = 256;
        options.height = 192;
        options.camera = {215.0, 28.0, 0.0, 35.0};
        options.lighting.sunAzimuthDeg = 240.0;
        options.lighting.sunElevationDeg = 35.0;
        options.verticalExaggeration = 1.5;
        return RenderHeightfield(testing::MesaTerrain(), options, testing::StrataColors(12.0));
    }();
    return image;
}

Image Shifted(const Image& src, int dx, int dy) {
    Image out(src.width, src.height);
    for (int y = 0; y < src.height; ++y) {
        for (int x = 0; x < src.width; ++x) {
            const int sx = std::clamp(x - dx, 0, src.width - 1);
            const int sy = std::clamp(y - dy, 0, src.height - 1);
            std::copy(src.Pixel(sx, sy), src.Pixel(sx, sy) + 4, out.Pixel(x, y));
        }
    }
    return out;
}

TEST(RenderImageDiff, GoldenMatchesItself) {
    const DiffResult diff = CompareImages(Golden(), Golden());
    EXPECT_TRUE(diff.pass) << diff.Summary();
    EXPECT_EQ(diff.maxError, 0);
    EXPECT_EQ(diff.differingFraction, 0.0);
}

TEST(RenderImageDiff, TwoPixelShiftFails) {
    for (auto [dx, dy] : {std::pair{2, 0}, std::pair{0, 2}, std::pair{-2, 0}}) {
        const DiffResult diff = CompareImages(Golden(), Shifted(Golden(), dx, dy));
        EXPECT_FALSE(diff.pass) << "shift " << dx << "," << dy << ": " << diff.Summary();
    }
}

TEST(RenderImageDiff, RecolouredRegionFails) {
    Image recoloured = Golden();
    // +20 on red over a 48x48 patch in the middle: 4.7% of a 256x192 picture.
    for (int y = 72; y < 120; ++y) {
        for (int x = 104; x < 152; ++x) {
            uint8_t* p = recoloured.Pixel(x, y);
            p[0] = uint8_t(std::min(255, p[0] + 20));
        }
    }
    const DiffResult diff = CompareImages(Golden(), recoloured);
    EXPECT_FALSE(diff.pass) << diff.Summary();
    EXPECT_GT(diff.psnrDb, 40.0) << "the percentile criterion, not PSNR, catches this";
}

TEST(RenderImageDiff, HueRotationFails) {
    Image rotated = Golden();
    for (size_t i = 0; i < rotated.rgba.size(); i += 4) {  // RGB -> GBR
        std::rotate(&rotated.rgba[i], &rotated.rgba[i + 1], &rotated.rgba[i + 3]);
    }
    EXPECT_FALSE(CompareImages(Golden(), rotated).pass);
}

TEST(RenderImageDiff, TinyNoisePasses) {
    Image noisy = Golden();
    uint32_t state = 12345u;  // fixed LCG: +-1 on about a third of the samples
    for (size_t i = 0; i < noisy.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        state = state * 1664525u + 1013904223u;
        const int r = int(state >> 30);  // 0..3
        if (r == 1 && noisy.rgba[i] < 255) ++noisy.rgba[i];
        if (r == 2 && noisy.rgba[i] > 0) --noisy.rgba[i];
    }
    const DiffResult diff = CompareImages(Golden(), noisy);
    EXPECT_TRUE(diff.pass) << diff.Summary();
    EXPECT_EQ(diff.maxError, 1);
    EXPECT_GT(diff.differingFraction, 0.5);
}

TEST(RenderImageDiff, SizeMismatchFails) {
    const Image small(10, 10);
    const DiffResult diff = CompareImages(Golden(), small);
    EXPECT_FALSE(diff.sameSize);
    EXPECT_FALSE(diff.pass);
}

TEST(RenderImageDiff, DiffImageAmplifiesDifferences) {
    Image a(4, 1, {100, 100, 100, 255});
    Image b = a;
    b.Pixel(2, 0)[1] = 110;
    const Image d = DiffImage(a, b, 8);
    EXPECT_EQ(d.Pixel(0, 0)[1], d.Pixel(1, 0)[1]);  // same ghost where equal
    EXPECT_EQ(d.Pixel(2, 0)[1], d.Pixel(0, 0)[1] + 80);
}

}  // namespace
}  // namespace strata::render
