// Scale-bar ticks and labels, and the bitmap font's metrics.
#include "render/scale_bar.h"

#include <gtest/gtest.h>

#include "render/font.h"

namespace strata::render {
namespace {

TEST(RenderScaleBar, NiceTicks) {
    EXPECT_EQ(NiceTicks(0.0, 10.0), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(NiceTicks(0.0, 7.3), (std::vector<double>{0, 2, 4, 6}));
    EXPECT_EQ(NiceTicks(-1.0, 1.0), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
    EXPECT_TRUE(NiceTicks(5.0, 1.0).empty());
}

TEST(RenderScaleBar, TickLabels) {
    EXPECT_EQ(FormatTick(2.5, 0.5), "2.5");
    EXPECT_EQ(FormatTick(20.0, 5.0), "20");
    EXPECT_EQ(FormatTick(-1e-17, 0.05), "0.00");
    EXPECT_EQ(FormatTick(-0.05, 0.05), "-0.05");
}

TEST(RenderFont, DrawsInkWithinTheTextBox) {
    EXPECT_EQ(TextWidth("AB", 1), 11);
    EXPECT_EQ(TextWidth("AB", 2), 22);
    Image image(20, 10, {255, 255, 255, 255});
    DrawText(image, 1, 1, "18", {0, 0, 0, 255});
    int ink = 0;
    for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 20; ++x) {
            if (image.Pixel(x, y)[0] == 0) {
                ++ink;
                EXPECT_TRUE(x >= 1 && x < 12 && y >= 1 && y < 8) << x << "," << y;
            }
        }
    }
    EXPECT_GT(ink, 20);
}

}  // namespace
}  // namespace strata::render
