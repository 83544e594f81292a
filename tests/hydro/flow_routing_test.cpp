// D8 routing and accumulation: every cell drains to an outlet, flow is conserved, directions
// are the steepest descent with the right distances, and the O(N) accumulation equals
// counting along every path.
#include "src/hydro/flow_routing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hydro_test_fields.h"
#include "src/common/error.h"

namespace strata::hydro {
namespace {

using test::MakeField;
using test::RandomField;

size_t ValidCells(const Heightfield& hf) {
    size_t n = 0;
    for (uint8_t v : hf.valid) n += v;
    return n;
}

/// The structural facts every routed field must have; returns the outlets' accumulation sum.
uint64_t CheckDrainage(const Heightfield& hf, const FlowField& flow) {
    uint64_t atOutlets = 0;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        if (!hf.valid[i]) {
            EXPECT_EQ(flow.direction[i], kD8NoData);
            EXPECT_EQ(flow.accumulation[i], 0u);
            continue;
        }
        EXPECT_GE(test::StepsToOutlet(flow, i), 0) << "cell " << i << " does not drain";
        if (flow.IsOutlet(i)) atOutlets += flow.accumulation[i];
    }
    return atOutlets;
}

TEST(FlowRouting, EveryCellDrainsAndOutletsCollectEveryCell) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const int levels = seed % 3 == 0 ? 4 : 0;
        const Heightfield hf = RandomField(30, 30, 100 + seed, levels, seed % 2 ? 0.08 : 0.0);
        const FlowField flow = RouteFlow(hf);
        EXPECT_EQ(CheckDrainage(hf, flow), ValidCells(hf)) << "seed " << seed;
    }
}

TEST(FlowRouting, AccumulationEqualsCountingAlongEveryPath) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const Heightfield hf =
            RandomField(30, 30, 200 + seed, seed % 4 == 0 ? 5 : 0, seed % 2 ? 0.05 : 0.0);
        const FlowField flow = RouteFlow(hf);
        ASSERT_EQ(flow.accumulation, test::BruteForceAccumulation(flow)) << "seed " << seed;
    }
}

TEST(FlowRouting, DirectionsAreTheSteepestDescentOnTheFilledSurface) {
    for (uint32_t seed = 1; seed <= 10; ++seed) {
        // Anisotropic cells: 30 m columns, 10 m rows.
        Heightfield hf = RandomField(25, 20, 300 + seed, seed % 2 ? 0 : 5, 0.03);
        hf.cellSizeX = 30.0;
        hf.cellSizeY = 10.0;
        const FilledSurface filled = FillDepressions(hf);
        const std::vector<uint8_t> dir = D8FlowDirections(hf, filled);
        const D8Distances dist(30.0, 10.0);
        const Grid grid(hf);
        for (int row = 1; row + 1 < hf.height; ++row)
            for (int col = 1; col + 1 < hf.width; ++col) {
                const size_t i = hf.Index(col, row);
                if (dir[i] >= 8) continue;
                const size_t r = size_t(ptrdiff_t(i) + grid.Offset(dir[i]));
                ASSERT_TRUE(hf.valid[r]);
                ASSERT_LE(filled.z[r], filled.z[i]);
                double best = 0.0;
                for (uint8_t d = 0; d < 8; ++d) {
                    const size_t m = size_t(ptrdiff_t(i) + grid.Offset(d));
                    if (hf.valid[m])
                        best = std::max(best, (double(filled.z[i]) - filled.z[m]) / dist.d[d]);
                }
                if (best > 0.0) {  // a strictly lower neighbour exists: steepest is taken
                    EXPECT_DOUBLE_EQ((double(filled.z[i]) - filled.z[r]) / dist.d[dir[i]], best);
                } else {  // a flat: the flood direction, on the flat
                    EXPECT_EQ(dir[i], filled.floodDirection[i]);
                    EXPECT_EQ(filled.z[r], filled.z[i]);
                }
            }
    }
}

TEST(FlowRouting, DiagonalDistanceFollowsTheCellShape) {
    // A plane falling 1 m per metre eastwards and 0.5 m per metre southwards.
    auto plane = [](double dx, double dy) {
        return MakeField(
            12, 12, [=](int col, int row) { return float(-(col * dx + 0.5 * row * dy)); }, dx, dy);
    };
    // Square 1 m cells: SE drops 1.5 m over sqrt(2) m (1.06) > E (1): diagonal.
    // 1 x 3 m cells: SE drops 2.5 m over sqrt(10) m (0.79) < E (1): east. Taking the diagonal
    // as sqrt(2) * cellSizeX would say 1.77 and keep SE.
    const Heightfield square = plane(1.0, 1.0), tall = plane(1.0, 3.0);
    const FlowField a = RouteFlow(square), b = RouteFlow(tall);
    for (int row = 1; row < 11; ++row)
        for (int col = 1; col < 11; ++col) {
            EXPECT_EQ(a.direction[square.Index(col, row)], 1) << col << "," << row;  // SE
            EXPECT_EQ(b.direction[tall.Index(col, row)], 0) << col << "," << row;    // E
        }
    EXPECT_DOUBLE_EQ(b.ContributingArea(tall.Index(11, 5)),
                     b.accumulation[tall.Index(11, 5)] * 3.0);
}

TEST(FlowRouting, FlatsDrainTowardsTheirOutlet) {
    // A flat plateau 6 m high with one lower cell on its southern edge: all of it drains there.
    Heightfield hf = MakeField(15, 11, [](int, int) { return 6.0f; });
    for (int col = 0; col < 15; ++col) hf.z[hf.Index(col, 0)] = 9.0f;  // walls, but outlets
    for (int row = 0; row < 11; ++row) hf.z[hf.Index(0, row)] = hf.z[hf.Index(14, row)] = 9.0f;
    for (int col = 0; col < 15; ++col) hf.z[hf.Index(col, 10)] = 9.0f;
    hf.z[hf.Index(7, 10)] = 2.0f;  // the one outlet below the plateau
    const FlowField flow = RouteFlow(hf);
    EXPECT_EQ(flow.accumulation[hf.Index(7, 10)], 13u * 9u + 1u);
}

TEST(FlowRouting, DegenerateGrids) {
    // One row, one column, one cell: every cell is on the edge, an outlet of its own.
    for (const auto& [w, h] : {std::pair{1, 1}, std::pair{7, 1}, std::pair{1, 5}}) {
        const Heightfield hf = MakeField(w, h, [](int col, int row) { return float(col + row); });
        const FlowField flow = RouteFlow(hf);
        for (size_t i = 0; i < hf.CellCount(); ++i) {
            EXPECT_TRUE(flow.IsOutlet(i));
            EXPECT_EQ(flow.accumulation[i], 1u);
        }
    }
    // 3 x 3 with the centre a pit: filled to the lowest rim cell, drains to it.
    Heightfield pit = MakeField(3, 3, [](int col, int row) { return float(5 + col + 3 * row); });
    pit.z[pit.Index(1, 1)] = 0.0f;
    const FlowField flow = RouteFlow(pit);
    EXPECT_EQ(flow.Receiver(pit.Index(1, 1)), pit.Index(0, 0));
    EXPECT_EQ(flow.accumulation[pit.Index(0, 0)], 2u);
}

TEST(FlowRouting, AccumulationRejectsCyclesAndDirectionsOffTheRaster) {
    // Two cells draining into each other.
    std::vector<uint8_t> dir(9, kD8Outlet);
    dir[4] = 0;  // centre -> east
    dir[5] = 4;  // east -> west (back to the centre)
    EXPECT_THROW(FlowAccumulation(dir, 3, 3), Error);
    std::vector<uint8_t> off(9, kD8Outlet);
    off[2] = 0;  // north-east corner -> east: off the raster
    EXPECT_THROW(FlowAccumulation(off, 3, 3), Error);
}

}  // namespace
}  // namespace strata::hydro
