// Rivers: a V-shaped valley's channel lies on its thalweg; on random fields the traced paths
// from the channel heads are exactly the channel network; mask sources, sinks, main river.
#include "src/hydro/river_network.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hydro_test_fields.h"
#include "src/common/error.h"
#include "src/hydro/still_water.h"

namespace strata::hydro {
namespace {

using test::MakeField;
using test::RandomField;

/// Two planes rising at `across` m/m either side of column `thalweg`, the thalweg itself
/// falling at `down` m/m towards the last row.
Heightfield VValley(int width, int height, int thalweg, double across, double down, double dx,
                    double dy) {
    return MakeField(
        width, height,
        [=](int col, int row) {
            return float(across * std::abs(col - thalweg) * dx + down * (height - 1 - row) * dy);
        },
        dx, dy);
}

void ExpectChannelOnThalweg(const Heightfield& hf, int thalweg) {
    const FlowField flow = RouteFlow(hf);
    // Ten rows of the valley drain into the thalweg above the channel head.
    const double cellArea = hf.cellSizeX * hf.cellSizeY;
    const double threshold = 10.0 * (hf.width - 2) * cellArea;
    const std::vector<uint8_t> channel = ChannelMask(flow, threshold);
    size_t channelCells = 0;
    for (int row = 0; row < hf.height; ++row)
        for (int col = 0; col < hf.width; ++col)
            if (channel[hf.Index(col, row)]) {
                EXPECT_EQ(col, thalweg) << "channel cell off the thalweg at row " << row;
                ++channelCells;
            }
    EXPECT_GT(channelCells, size_t(hf.height / 2));
    // One head; its river runs straight down the thalweg to the last row.
    const RiverNetwork net = ChannelNetwork(flow, threshold);
    ASSERT_EQ(net.reaches.size(), 1u);
    const std::vector<uint32_t> main = MainRiver(flow, net);
    ASSERT_EQ(main.size(), channelCells);
    for (size_t k = 0; k < main.size(); ++k) {
        EXPECT_EQ(int(main[k] % hf.width), thalweg);
        if (k) {
            EXPECT_EQ(main[k], main[k - 1] + hf.width);  // one row south per step
        }
    }
    EXPECT_EQ(main.back(), hf.Index(thalweg, hf.height - 1));
    ASSERT_EQ(net.ends.size(), 1u);
    EXPECT_EQ(net.ends[0], main.back());
}

TEST(Rivers, VValleyChannelIsExactlyTheThalweg) {
    ExpectChannelOnThalweg(VValley(41, 60, 20, 0.3, 0.05, 10.0, 10.0), 20);
    ExpectChannelOnThalweg(VValley(40, 50, 13, 0.2, 0.08, 10.0, 10.0), 13);  // off-centre
}

TEST(Rivers, VValleyOnAnisotropicCells) {
    // 30 m columns, 10 m rows: the side slopes now drain diagonally (9.5 m over 31.6 m beats
    // 9 m over 30 m) yet still into the thalweg.
    ExpectChannelOnThalweg(VValley(31, 60, 15, 0.3, 0.05, 30.0, 10.0), 15);
    ExpectChannelOnThalweg(VValley(31, 40, 10, 0.3, 0.05, 5.0, 20.0), 10);
}

TEST(Rivers, TracedPathsAreExactlyTheChannelNetwork) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        const Heightfield hf =
            RandomField(30, 30, 400 + seed, seed % 3 ? 0 : 5, seed % 2 ? 0.05 : 0.0);
        const FlowField flow = RouteFlow(hf);
        const double threshold = 8.0;  // cells of 1 m^2
        const std::vector<uint8_t> channel = ChannelMask(flow, threshold);
        const std::vector<uint32_t> heads = ChannelHeads(flow, threshold);
        ASSERT_FALSE(heads.empty());
        for (uint32_t h : heads) {  // no channel cell drains into a head
            for (size_t i = 0; i < flow.CellCount(); ++i)
                if (channel[i] && flow.Receiver(i) == h) ADD_FAILURE() << "head " << h;
        }
        const RiverNetwork net = TraceRivers(flow, heads);
        EXPECT_EQ(net.Mask(flow), channel) << "seed " << seed;
        EXPECT_EQ(net.CellCount(), CountSet(channel));  // each cell in one reach
        for (size_t r = 0; r < net.reaches.size(); ++r) {
            const std::vector<uint32_t> path = net.PathOf(r);
            ASSERT_EQ(path, PathToOutlet(flow, net.reaches[r].source)) << "reach " << r;
            EXPECT_EQ(path.back(), net.reaches[r].end);
            EXPECT_TRUE(flow.IsOutlet(net.reaches[r].end));
            EXPECT_TRUE(std::binary_search(net.ends.begin(), net.ends.end(), path.back()));
        }
        // The main river: from a head to the end with the largest accumulation, taking the
        // largest inflow at each confluence.
        const std::vector<uint32_t> main = MainRiver(flow, net);
        ASSERT_FALSE(main.empty());
        for (uint32_t e : net.ends) EXPECT_LE(flow.accumulation[e], flow.accumulation[main.back()]);
        EXPECT_TRUE(std::binary_search(heads.begin(), heads.end(), main.front()));
        EXPECT_EQ(main, PathToOutlet(flow, main.front()));
        for (size_t k = 1; k < main.size(); ++k)
            for (size_t i = 0; i < flow.CellCount(); ++i)
                if (channel[i] && flow.Receiver(i) == main[k]) {
                    EXPECT_LE(flow.accumulation[i], flow.accumulation[main[k - 1]]);
                }
    }
}

TEST(Rivers, MaskSourcesAndSourcesOnAnotherRiver) {
    const Heightfield hf = VValley(21, 30, 10, 0.3, 0.05, 10.0, 10.0);
    const FlowField flow = RouteFlow(hf);
    std::vector<float> mask(hf.CellCount(), 0.0f);
    mask[hf.Index(4, 5)] = 1.0f;    // on the west slope: runs to the thalweg, then down it
    mask[hf.Index(10, 20)] = 0.5f;  // on the thalweg below where the first arrives
    mask[hf.Index(15, 8)] = -1.0f;  // not a source
    const std::vector<uint32_t> sources = SourcesFromMask(flow, mask);
    ASSERT_EQ(sources,
              (std::vector<uint32_t>{uint32_t(hf.Index(4, 5)), uint32_t(hf.Index(10, 20))}));
    const RiverNetwork net = TraceRivers(flow, sources);
    ASSERT_EQ(net.reaches.size(), 2u);
    EXPECT_TRUE(net.reaches[1].cells.empty());  // its source is on the first river
    EXPECT_EQ(net.reaches[1].joins, 0);
    EXPECT_EQ(net.reaches[1].end, net.reaches[0].end);
    EXPECT_EQ(net.PathOf(1), PathToOutlet(flow, uint32_t(hf.Index(10, 20))));
    EXPECT_EQ(net.ends, std::vector<uint32_t>{uint32_t(hf.Index(10, 29))});
    EXPECT_THROW(SourcesFromMask(flow, std::vector<float>(5, 1.0f)), Error);
}

TEST(Rivers, RiversEndWhereTheyReachTheSea) {
    // The valley runs into a sea: its lowest rows lie below the sea level.
    const Heightfield hf = VValley(21, 40, 10, 0.3, 0.05, 10.0, 10.0);
    const double level = 0.05 * 10.0 * 5.5;  // rows 34..39 of the thalweg are below it
    const std::vector<uint8_t> sea = SeaMask(hf, level);
    const FlowField flow = RouteFlow(hf, &sea);
    const RiverNetwork net = ChannelNetwork(flow, 5.0 * 19 * 100.0, &sea);
    ASSERT_EQ(net.ends.size(), 1u);
    EXPECT_EQ(net.ends[0], hf.Index(10, 34));  // the first sea cell on the thalweg
    EXPECT_TRUE(sea[net.ends[0]]);
    const std::vector<uint32_t> main = MainRiver(flow, net);
    for (size_t k = 0; k + 1 < main.size(); ++k) EXPECT_FALSE(sea[main[k]]);
}

TEST(Rivers, EmptyNetworkAndBadSources) {
    const Heightfield hf = VValley(11, 11, 5, 0.3, 0.05, 1.0, 1.0);
    const FlowField flow = RouteFlow(hf);
    const RiverNetwork none = ChannelNetwork(flow, 1e9);
    EXPECT_TRUE(none.reaches.empty());
    EXPECT_TRUE(MainRiver(flow, none).empty());
    EXPECT_THROW(TraceRivers(flow, {uint32_t(hf.CellCount())}), Error);
}

}  // namespace
}  // namespace strata::hydro
