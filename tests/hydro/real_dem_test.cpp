// The hydrology on the sample real DEMs (terrains/), read through GDAL: structural facts only
// (every valid cell drains to an outlet, flow is conserved, rivers end at outlets). Skipped without
// the data.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "hydro_test_fields.h"
#include "src/hydro/hydrology.h"
#include "src/terrain/gdal_heightfield.h"

namespace strata::hydro {
namespace {

const std::string kDemDir = std::string(STRATA_TERRAINS_DIR) + "/";

Heightfield ReadOrSkip(const std::string& name, bool& skip) {
    const std::string path = kDemDir + name;
    skip = !std::filesystem::exists(path);
    return skip ? Heightfield{} : ReadHeightfield(path);
}

void CheckRealDem(const Heightfield& hf, double channelArea) {
    size_t valid = 0;
    for (uint8_t v : hf.valid) valid += v;
    const FilledSurface filled = FillDepressions(hf);
    const FlowField flow = MakeFlowField(hf, D8FlowDirections(hf, filled));
    uint64_t atOutlets = 0;
    size_t outlets = 0;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        if (!hf.valid[i]) {
            ASSERT_EQ(flow.direction[i], kD8NoData);
            continue;
        }
        ASSERT_GE(filled.z[i], hf.z[i]);
        ASSERT_GE(test::StepsToOutlet(flow, i), 0) << "cell " << i << " does not drain";
        if (flow.IsOutlet(i)) atOutlets += flow.accumulation[i], ++outlets;
    }
    EXPECT_EQ(atOutlets, valid);
    const RiverNetwork net = ChannelNetwork(flow, channelArea);
    ASSERT_FALSE(net.reaches.empty());
    EXPECT_EQ(net.Mask(flow), ChannelMask(flow, channelArea));
    const std::vector<uint32_t> main = MainRiver(flow, net);
    ASSERT_FALSE(main.empty());
    EXPECT_TRUE(flow.IsOutlet(main.back()));
    EXPECT_EQ(main, PathToOutlet(flow, main.front()));
    std::cout << "  " << hf.width << " x " << hf.height << ", " << valid << " valid cells of "
              << hf.cellSizeX << " x " << hf.cellSizeY << " m; " << filled.raisedCells
              << " raised by filling; " << outlets << " outlets; " << net.reaches.size()
              << " channel heads >= " << channelArea * 1e-6 << " km^2, " << net.ends.size()
              << " river outlets; main river " << main.size() << " cells, outlet ("
              << main.back() % hf.width << ", " << main.back() / hf.width << ") draining "
              << flow.ContributingArea(main.back()) * 1e-6 << " km^2\n";
}

TEST(RealDem, JacksboroSrtmDrainsEverywhere) {
    bool skip = false;
    const Heightfield hf = ReadOrSkip("jacksboro_fault_tn_srtm3.tif", skip);
    if (skip) GTEST_SKIP() << "no " << kDemDir << "jacksboro_fault_tn_srtm3.tif";
    CheckRealDem(hf, 1e6);
}

TEST(RealDem, KagweneWithNodataDrainsEverywhere) {
    bool skip = false;
    const Heightfield hf = ReadOrSkip("kagwene_cameroon_30m_utm32n.tif", skip);
    if (skip) GTEST_SKIP() << "no " << kDemDir << "kagwene_cameroon_30m_utm32n.tif";
    ASSERT_GT(hf.masked.nodata, 0u);
    CheckRealDem(hf, 0.2e6);
    // A lake seeded at the lowest interior valid cell, 5 m deep: connected, below its level.
    size_t lowest = hf.CellCount();
    for (int row = 1; row + 1 < hf.height; ++row)
        for (int col = 1; col + 1 < hf.width; ++col)
            if (hf.IsValid(col, row) &&
                (lowest == hf.CellCount() || hf.At(col, row) < hf.z[lowest]))
                lowest = hf.Index(col, row);
    StillWaterSources lake;
    lake.lakes.push_back({int(lowest % hf.width), int(lowest / hf.width), hf.z[lowest] + 5.0});
    const std::vector<uint8_t> wet = StillWaterMask(hf, lake);
    EXPECT_TRUE(wet[lowest]);
    for (size_t i = 0; i < wet.size(); ++i)
        if (wet[i]) {
            EXPECT_TRUE(hf.valid[i] && hf.z[i] < hf.z[lowest] + 5.0);
        }
    std::cout << "  lake 5 m above the lowest interior cell: " << CountSet(wet) << " cells\n";
}

}  // namespace
}  // namespace strata::hydro
