// Priority-Flood depression filling against its definition (the minimax path height to an
// outlet, brute force), on pits, flats and nodata holes.
#include "src/hydro/priority_flood.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hydro_test_fields.h"
#include "src/common/error.h"
#include "src/hydro/d8.h"

namespace strata::hydro {
namespace {

using test::MakeField;
using test::RandomField;

TEST(PriorityFlood, FillsAPitToItsSpillHeightAndNothingElse) {
    // A plane rising to the north-east with a 4 x 4 pit at 1 m; the pit's lowest rim cell
    // is the lowest of its 20 neighbours.
    auto plane = [](int col, int row) { return float(10 + col + (20 - row)); };
    const Heightfield hf = MakeField(20, 20, [&](int col, int row) {
        return (col >= 8 && col < 12 && row >= 8 && row < 12) ? 1.0f : plane(col, row);
    });
    const FilledSurface f = FillDepressions(hf);
    const float spill = plane(7, 12);  // south-west corner neighbour: lowest col, highest row
    EXPECT_EQ(f.raisedCells, 16u);
    for (int row = 0; row < 20; ++row)
        for (int col = 0; col < 20; ++col) {
            const size_t i = hf.Index(col, row);
            const bool pit = col >= 8 && col < 12 && row >= 8 && row < 12;
            EXPECT_EQ(f.z[i], pit ? spill : hf.z[i]) << col << "," << row;
        }
}

TEST(PriorityFlood, EdgesAndNodataNeighboursAreOutlets) {
    Heightfield hf = MakeField(9, 9, [](int, int) { return 5.0f; });
    hf.valid[hf.Index(4, 4)] = 0;
    const FilledSurface f = FillDepressions(hf);
    for (int row = 0; row < 9; ++row)
        for (int col = 0; col < 9; ++col) {
            const uint8_t d = f.floodDirection[hf.Index(col, row)];
            const bool edge = col == 0 || row == 0 || col == 8 || row == 8;
            const bool nextToHole = std::abs(col - 4) <= 1 && std::abs(row - 4) <= 1;
            if (col == 4 && row == 4)
                EXPECT_EQ(d, kD8NoData);
            else if (edge || nextToHole)
                EXPECT_EQ(d, kD8Outlet) << col << "," << row;
            else
                EXPECT_LT(d, 8) << col << "," << row;
        }
}

TEST(PriorityFlood, SinkCellsAreOutlets) {
    // A closed basin drains into a sink cell at its centre instead of filling.
    const Heightfield hf = MakeField(15, 15, [](int col, int row) {
        return float(std::max(std::abs(col - 7), std::abs(row - 7)) == 7 ? 20 : 1 + col);
    });
    std::vector<uint8_t> sinks(hf.CellCount(), 0);
    EXPECT_GT(FillDepressions(hf).raisedCells, 0u);
    sinks[hf.Index(1, 7)] = 1;  // the basin's lowest column holds the sink
    const FilledSurface f = FillDepressions(hf, &sinks);
    EXPECT_EQ(f.floodDirection[hf.Index(1, 7)], kD8Outlet);
    EXPECT_EQ(f.raisedCells, 0u);  // every basin cell now drains down to the sink
    EXPECT_EQ(f.z, hf.z);
}

TEST(PriorityFlood, EqualsTheMinimaxDefinitionOnRandomFields) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const int levels = seed % 3 == 0 ? 6 : 0;  // every third field full of flats
        const double holes = seed % 2 == 0 ? 0.05 : 0.0;
        const Heightfield hf = RandomField(30, 30, seed, levels, holes);
        const FilledSurface f = FillDepressions(hf);
        ASSERT_EQ(f.z, test::BruteForceFill(hf, nullptr)) << "seed " << seed;
        // The flood directions never rise and lead to an outlet.
        const Grid grid(hf);
        for (size_t i = 0; i < hf.CellCount(); ++i) {
            size_t c = i, steps = 0;
            while (f.floodDirection[c] < 8 && steps++ <= hf.CellCount()) {
                const size_t next = size_t(ptrdiff_t(c) + grid.Offset(f.floodDirection[c]));
                ASSERT_TRUE(hf.valid[next]);
                ASSERT_LE(f.z[next], f.z[c]);
                c = next;
            }
            EXPECT_NE(f.floodDirection[c], 254) << "unflooded cell, seed " << seed;
            if (hf.valid[i]) {
                EXPECT_EQ(f.floodDirection[c], kD8Outlet) << "seed " << seed;
            }
        }
    }
}

TEST(PriorityFlood, RejectsAMaskOfTheWrongSize) {
    const Heightfield hf = MakeField(5, 5, [](int, int) { return 0.0f; });
    const std::vector<uint8_t> sinks(24, 0);
    EXPECT_THROW(FillDepressions(hf, &sinks), Error);
}

}  // namespace
}  // namespace strata::hydro
