// The eroded heightmap on the input's grid from the rock lattice's columns.
#include <gtest/gtest.h>

#include <cmath>

#include "src/export/eroded_surface.h"

namespace strata {
namespace {

// A 4 x 1 input of 0.25 m cells over two lattice columns of 0.5 m, both 1 m high at their
// centres; one input cell stands 3 m above its column (a spike the lattice does not resolve).
struct CliffCase {
    Heightfield input;
    ErodedSurface e;
    CliffCase() {
        input.width = 4;
        input.height = 1;
        input.cellSizeX = input.cellSizeY = 0.25;
        input.z = {1.0f, 4.0f, 1.2f, 1.0f};
        input.valid = {1, 1, 1, 1};
        e.nx = 2;
        e.ny = 1;
        e.spacing = 0.5;
        e.latticeSurface = {1.0f, 1.0f};
        e.surfaceLowering = {0.0f, 0.0f};
    }
};

TEST(ErodedHeightfield, UnchangedColumnsKeepTheirBits) {
    CliffCase c;
    const Heightfield out = ErodedHeightfield(c.input, c.e);
    EXPECT_EQ(out.z, c.input.z);
    EXPECT_EQ(ErosionDepth(c.input, out), std::vector<float>(4, 0.0f));
}

// A piece at rest raises the first column's top to 2.5 m: the spike keeps at most half a
// spacing of its offset (2.75 m), not its 3 m (5.5 m, above anything there).
TEST(ErodedHeightfield, APieceAtRestRaisesACliffCellToThePieceNotAboveIt) {
    CliffCase c;
    c.e.surfaceLowering[0] = -1.5f;
    const Heightfield out = ErodedHeightfield(c.input, c.e);
    EXPECT_FLOAT_EQ(out.z[0], 2.5f);
    EXPECT_FLOAT_EQ(out.z[1], 2.75f);
    EXPECT_EQ(out.z[2], c.input.z[2]);
    const std::vector<float> depth = ErosionDepth(c.input, out);
    EXPECT_FLOAT_EQ(depth[0], -1.5f);
    EXPECT_FLOAT_EQ(depth[1], 1.25f);
}

// Erosion lowers the columns by 0.5 and 0.3 m: the spike goes down with its column; a cell
// below its column's centre (0.6 m) stops half a spacing below the column's new top instead of
// at 0.1 m. Erosion never raises a cell.
TEST(ErodedHeightfield, ErosionLowersCellsWithTheirColumnAndNeverRaisesOne) {
    CliffCase c;
    c.e.surfaceLowering = {0.5f, 0.3f};
    c.input.z[0] = 0.6f;
    const Heightfield out = ErodedHeightfield(c.input, c.e);
    EXPECT_FLOAT_EQ(out.z[0], 0.25f);
    EXPECT_FLOAT_EQ(out.z[1], 3.5f);
    EXPECT_FLOAT_EQ(out.z[2], 0.9f);
    EXPECT_FLOAT_EQ(out.z[3], 0.7f);
    for (size_t i = 0; i < 4; ++i) EXPECT_LE(out.z[i], c.input.z[i]) << i;
}

// A cell on a cliff's top (4 m) inside the foot's column (1 m) follows the column beside it at
// its own height: unchanged when a piece comes to rest at the foot; lowered with the top when
// the top's rock goes (a fallen arch's stack: the cell kept 6 m beside the fallen top).
TEST(ErodedHeightfield, ACliffCellFollowsTheColumnAtItsHeight) {
    CliffCase c;
    c.e.latticeSurface[1] = 4.0f;
    c.input.z = {1.0f, 4.0f, 4.0f, 4.0f};
    c.e.surfaceLowering[0] = -1.5f;
    Heightfield out = ErodedHeightfield(c.input, c.e);
    EXPECT_FLOAT_EQ(out.z[0], 2.5f);
    EXPECT_EQ(out.z[1], 4.0f);
    c.e.surfaceLowering = {0.0f, 0.9f};
    out = ErodedHeightfield(c.input, c.e);
    EXPECT_EQ(out.z[0], 1.0f);
    for (size_t i = 1; i < 4; ++i) EXPECT_FLOAT_EQ(out.z[i], 3.1f) << i;
    // The masks take each cell's column as the heightmap does.
    EXPECT_EQ(ToInputGrid(c.input, c.e, {10.0f, 20.0f}, -1.0f),
              (std::vector<float>{10.0f, 20.0f, 20.0f, 20.0f}));
}

// A closed (nodata) column never stands in for a cell beside it.
TEST(ErodedHeightfield, AClosedColumnStandsForNoOtherCell) {
    CliffCase c;
    c.e.latticeSurface[1] = NAN;
    c.e.surfaceLowering[0] = -1.5f;
    const Heightfield out = ErodedHeightfield(c.input, c.e);
    EXPECT_FLOAT_EQ(out.z[1], 2.75f);
    EXPECT_EQ(ToInputGrid(c.input, c.e, {10.0f, 20.0f}, -1.0f)[1], 10.0f);
}

}  // namespace
}  // namespace strata
