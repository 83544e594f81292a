// water.fill = "lake": the seed is checked, the level is the basin's spill height (or
// water.lake_level), and only the seeded basin holds water.
#include "src/erode/lake.h"

#include <gtest/gtest.h>

#include "src/common/error.h"
#include "src/scene/still_water_columns.h"

namespace strata {
namespace {

// 20 x 10 unit cells at 10 m, with two pits of floor 2 m: A (cols 3..6) spilling at 7 m into
// a channel to the north edge, B (cols 13..16) at 10 m.
Heightfield TwoPits() {
    Heightfield h;
    h.width = 20;
    h.height = 10;
    h.sourcePath = "pits.tif";
    for (int row = 0; row < h.height; ++row)
        for (int col = 0; col < h.width; ++col) {
            float z = 10.0f;
            if (row >= 3 && row < 7 && ((col >= 3 && col < 7) || (col >= 13 && col < 17))) z = 2.0f;
            if ((row == 4 && col == 7) || (col == 7 && row < 4)) z = 7.0f;
            h.z.push_back(z);
        }
    h.valid.assign(h.z.size(), 1);
    return h;
}

SceneConfig LakeAt(double col, double row) {
    SceneConfig c;
    c.water.fill = "lake";
    c.water.lakeCol = col;
    c.water.lakeRow = row;
    return c;
}

TEST(Lake, AutoLevelIsTheSpillHeightAndOnlyTheSeededBasinFills) {
    const Heightfield h = TwoPits();
    SceneConfig c = LakeAt(4, 5);
    const std::string said = ResolveLake(c, h);
    EXPECT_NE(said.find("level 7 m"), std::string::npos) << said;
    EXPECT_DOUBLE_EQ(c.water.level, 7.0);
    ASSERT_TRUE(c.water.lakeXY);
    EXPECT_DOUBLE_EQ((*c.water.lakeXY)[0], 4.0);
    EXPECT_DOUBLE_EQ((*c.water.lakeXY)[1], 4.0);  // y north from the last row: 9 - 5
    const std::vector<uint8_t> wet =
        StillWaterColumns(h.z, h.width, h.height, c.water, GridColumn{4, 5});
    size_t count = 0;
    for (uint8_t w : wet) count += w;
    EXPECT_EQ(count, 16u);  // pit A only; B lies below 7 m too but is not connected
    EXPECT_TRUE(wet[h.Index(3, 3)]);
    EXPECT_FALSE(wet[h.Index(14, 4)]);
}

TEST(Lake, AGivenLevelIsUsedAndMustBeAboveTheSeed) {
    const Heightfield h = TwoPits();
    SceneConfig c = LakeAt(14, 4);
    c.water.lakeLevel = 5.0;
    ResolveLake(c, h);
    EXPECT_DOUBLE_EQ(c.water.level, 5.0);
    c.water.lakeLevel = 1.0;
    EXPECT_THROW(ResolveLake(c, h), UsageError);
}

TEST(Lake, BadSeedsAreRefusedNamingTheKey) {
    Heightfield h = TwoPits();
    auto message = [&](SceneConfig c) {
        try {
            ResolveLake(c, h);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(LakeAt(20, 4)).find("water.lake_col"), std::string::npos);
    EXPECT_NE(message(LakeAt(4, -1)).find("water.lake_row"), std::string::npos);
    EXPECT_NE(message(LakeAt(4.5, 4)).find("water.lake_col"), std::string::npos);
    EXPECT_NE(message(LakeAt(0, 0)).find("no closed basin"), std::string::npos);
    h.valid[h.Index(4, 5)] = 0;
    EXPECT_NE(message(LakeAt(4, 5)).find("nodata"), std::string::npos);
    SceneConfig sea;
    EXPECT_EQ(ResolveLake(sea, h), "");  // other fills: nothing to resolve
    EXPECT_THROW(StillWaterColumns(h.z, h.width, h.height, LakeAt(4, 5).water, std::nullopt),
                 UsageError);
}

}  // namespace
}  // namespace strata
