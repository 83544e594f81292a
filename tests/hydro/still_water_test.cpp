// Still water: the sea floods what is connected to the edge below its level, lakes what is
// connected to their seed; closed pits stay dry, nodata is a wall.
#include "src/hydro/still_water.h"

#include <gtest/gtest.h>

#include "hydro_test_fields.h"
#include "src/common/error.h"

namespace strata::hydro {
namespace {

using test::MakeField;

// A 10 m plateau (40 x 30) with a bay cut in from the west edge (rows 10..19, cols 0..14,
// at -2 m) and two closed pits (at -5 m and 3 m) inside the plateau.
Heightfield BayAndPits() {
    return MakeField(40, 30, [](int col, int row) {
        if (row >= 10 && row < 20 && col < 15) return -2.0f;              // the bay
        if (row >= 4 && row < 8 && col >= 25 && col < 30) return -5.0f;   // pit A, 20 cells
        if (row >= 20 && row < 26 && col >= 30 && col < 36) return 3.0f;  // pit B, 36 cells
        return 10.0f;
    });
}

bool Wet(const Heightfield& hf, const std::vector<uint8_t>& mask, int col, int row) {
    return mask[hf.Index(col, row)] != 0;
}

TEST(StillWater, SeaFloodsTheBayNotTheClosedPits) {
    const Heightfield hf = BayAndPits();
    const std::vector<uint8_t> sea = SeaMask(hf, 0.0);
    EXPECT_EQ(CountSet(sea), 10u * 15u);  // exactly the bay
    EXPECT_TRUE(Wet(hf, sea, 0, 15));
    EXPECT_TRUE(Wet(hf, sea, 14, 10));
    EXPECT_FALSE(Wet(hf, sea, 15, 15));  // the plateau at the bay's head
    EXPECT_FALSE(Wet(hf, sea, 27, 5));   // pit A lies below sea level but is closed
    // What "every cell below the level" would have flooded: the bay and pit A.
    size_t below = 0;
    for (float z : hf.z) below += z < 0.0f;
    EXPECT_EQ(below, 150u + 20u);
}

TEST(StillWater, SeaAboveThePlateauFloodsEverything) {
    const Heightfield hf = BayAndPits();
    EXPECT_EQ(CountSet(SeaMask(hf, 10.5)), hf.CellCount());
    // At exactly the plateau's height the plateau is dry (strictly below) and still closes
    // both pits: only the bay floods.
    EXPECT_EQ(CountSet(SeaMask(hf, 10.0)), 150u);
}

TEST(StillWater, LakeSeedFloodsItsOwnLakeOnly) {
    const Heightfield hf = BayAndPits();
    StillWaterSources lakeB;
    lakeB.lakes.push_back({32, 22, 4.0});
    const std::vector<uint8_t> b = StillWaterMask(hf, lakeB);
    EXPECT_EQ(CountSet(b), 36u);
    EXPECT_TRUE(Wet(hf, b, 30, 20));
    EXPECT_FALSE(Wet(hf, b, 27, 5));  // pit A is lower but not connected
    EXPECT_FALSE(Wet(hf, b, 0, 15));  // nor is the bay

    // A seed on terrain at or above its level, or outside the raster, floods nothing.
    StillWaterSources dry;
    dry.lakes = {{32, 22, 3.0}, {5, 5, 9.0}, {-1, 3, 100.0}, {40, 0, 100.0}};
    EXPECT_EQ(CountSet(StillWaterMask(hf, dry)), 0u);
}

TEST(StillWater, SourcesCombineIndependentlyOfTheirOrder) {
    // Nested basins: a deep pit (level 4) inside a wide basin (level 8) whose rim is at 9 m.
    const Heightfield hf = MakeField(30, 30, [](int col, int row) {
        if (col >= 12 && col < 18 && row >= 12 && row < 18) return 1.0f;  // inner pit
        if (col >= 10 && col < 20 && row >= 10 && row < 20) return 6.0f;  // ledge
        if (col >= 4 && col < 26 && row >= 4 && row < 26) return 7.0f;    // basin floor
        return 9.0f;
    });
    const LakeSeed inner{14, 14, 4.0}, wide{5, 5, 8.0};
    StillWaterSources innerOnly, wideOnly, both, bothReversed;
    innerOnly.lakes = {inner};
    wideOnly.lakes = {wide};
    both.lakes = {inner, wide};
    bothReversed.lakes = {wide, inner};
    EXPECT_EQ(CountSet(StillWaterMask(hf, innerOnly)), 36u);
    EXPECT_EQ(CountSet(StillWaterMask(hf, wideOnly)), 22u * 22u);
    // The wide lake at 8 m covers the pit: the union is the wide lake, in either order.
    EXPECT_EQ(StillWaterMask(hf, both), StillWaterMask(hf, wideOnly));
    EXPECT_EQ(StillWaterMask(hf, bothReversed), StillWaterMask(hf, wideOnly));
    // And a lower wide level leaves the pit's own lake to the inner seed.
    both.lakes[1] = {11, 11, 6.5};  // on the ledge (6 m); the basin floor (7 m) stays dry
    EXPECT_EQ(CountSet(StillWaterMask(hf, both)), 10u * 10u);
}

TEST(StillWater, AHigherLakeFloodsThroughALowerOne) {
    // A corridor: ledge A (7 m), pit B (1 m), ledge C (7 m), walled at 9 m. The lake seeded
    // on A at 8 m reaches C only through B, which the pit's own lake (4 m) also floods.
    const Heightfield hf = MakeField(12, 5, [](int col, int row) {
        if (row != 2 || col < 1 || col > 10) return 9.0f;
        return (col >= 4 && col <= 6) ? 1.0f : 7.0f;
    });
    StillWaterSources pitFirst, ledgeFirst;
    pitFirst.lakes = {{5, 2, 4.0}, {1, 2, 8.0}};
    ledgeFirst.lakes = {{1, 2, 8.0}, {5, 2, 4.0}};
    EXPECT_EQ(CountSet(StillWaterMask(hf, pitFirst)), 10u);
    EXPECT_EQ(CountSet(StillWaterMask(hf, ledgeFirst)), 10u);
}

TEST(StillWater, NodataIsNeitherWaterNorAConnection) {
    // A channel below sea level whose only link to the edge is through a nodata cell.
    Heightfield hf = MakeField(20, 9, [](int col, int row) {
        return (row == 4 && col <= 15) ? -1.0f : 5.0f;  // from the west edge to col 15
    });
    const std::vector<uint8_t> open = SeaMask(hf, 0.0);
    EXPECT_EQ(CountSet(open), 16u);  // through the edge cell (0, 4)
    hf.valid[hf.Index(1, 4)] = 0;    // cut the channel by a nodata cell
    const std::vector<uint8_t> cut = SeaMask(hf, 0.0);
    EXPECT_EQ(CountSet(cut), 1u);  // only the edge cell itself
    EXPECT_FALSE(Wet(hf, cut, 1, 4));
    // Valid cells next to nodata may count as the sea's edge, when asked.
    StillWaterSources clipped;
    clipped.seaLevel = 0.0;
    clipped.nodataBorderIsEdge = true;
    EXPECT_EQ(CountSet(StillWaterMask(hf, clipped)), 15u);
}

TEST(StillWater, MalformedHeightfieldThrows) {
    Heightfield hf = MakeField(4, 4, [](int, int) { return 0.0f; });
    hf.valid.pop_back();
    EXPECT_THROW(SeaMask(hf, 1.0), Error);
}

}  // namespace
}  // namespace strata::hydro
