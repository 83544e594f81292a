// Closed basins: each depression Priority-Flood fills, with its deepest cell, spill height and
// the volume it holds at the brim.
#include "src/hydro/basins.h"

#include <gtest/gtest.h>

#include "hydro_test_fields.h"

namespace strata::hydro {
namespace {

using test::MakeField;

// A 10 m plateau rising to the east, with two closed pits: A (4 x 5 cells, floor 2 m, drained
// at 7 m by a channel from its east side to the east edge) and B (3 x 3 cells, floor 6 m).
Heightfield TwoPits() {
    return MakeField(30, 20, [](int col, int row) {
        if (row >= 4 && row < 8 && col >= 10 && col < 15) return 2.0f;    // pit A
        if (row == 5 && col >= 15) return 7.0f;                           // A's outlet
        if (row >= 12 && row < 15 && col >= 20 && col < 23) return 6.0f;  // pit B
        return 10.0f + 0.01f * float(col);
    });
}

TEST(ClosedBasins, FindsEachPitWithItsSpillHeightAndVolume) {
    const Heightfield hf = TwoPits();
    const FilledSurface filled = FillDepressions(hf);
    const std::vector<ClosedBasin> basins = ClosedBasins(hf, filled);
    ASSERT_EQ(basins.size(), 2u);
    // A: 20 cells filled to its outlet's 7 m: 20 x 5 m (unit cells), the largest first.
    const ClosedBasin& a = basins[0];
    EXPECT_EQ(a.col, 10);
    EXPECT_EQ(a.row, 4);
    EXPECT_FLOAT_EQ(float(a.spillHeight), 7.0f);
    EXPECT_FLOAT_EQ(float(a.maxDepth), 5.0f);
    EXPECT_EQ(a.cells, 20u);
    EXPECT_NEAR(a.volume, 20 * 5.0, 1e-9);
    // B: 9 cells up to its lowest rim cell, 10 + 0.01 * 19 m.
    const ClosedBasin& b = basins[1];
    EXPECT_EQ(b.cells, 9u);
    EXPECT_NEAR(b.spillHeight, 10.19, 1e-5);
    EXPECT_NEAR(b.volume, 9 * 4.19, 1e-4);
    EXPECT_NEAR(SpillHeightAt(filled, 21, 13), 10.19, 1e-5);
    EXPECT_FLOAT_EQ(float(SpillHeightAt(filled, 0, 0)), hf.At(0, 0));  // drains: not raised
    EXPECT_EQ(ClosedBasins(hf, filled, 10).size(), 1u);                // B is under 10 cells
}

}  // namespace
}  // namespace strata::hydro
