// Tests of the OpenVDB solid export: level-set class, signs, surface position, file hygiene.
#include "src/export/vdb_solid.h"

#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "src/common/error.h"

namespace strata {
namespace {

namespace fs = std::filesystem;
using Points = std::vector<std::array<float, 3>>;

constexpr double kSpacing = 0.5;
constexpr double kRadius = 4.0;
const openvdb::Vec3d kCentre(100.0, -20.0, 7.0);

// Lattice points (spacing kSpacing) inside a sphere of kRadius around kCentre.
Points LatticePointsInSphere() {
    Points pts;
    const int n = static_cast<int>(kRadius / kSpacing);
    for (int k = -n; k <= n; ++k)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                if (std::sqrt(double(i * i + j * j + k * k)) * kSpacing > kRadius) continue;
                pts.push_back({float(kCentre.x() + i * kSpacing), float(kCentre.y() + j * kSpacing),
                               float(kCentre.z() + k * kSpacing)});
            }
    return pts;
}

// Those points as the voxels of an occupancy grid (voxel = kSpacing).
OccupancyGrid LatticeSphere() { return VoxelizeParticles(LatticePointsInSphere(), kSpacing); }

// The solid's level set of LatticeSphere(), written alone to `path`.
void WriteSphereVdb(const std::string& path, const VdbExportOptions& opts = {}) {
    WriteVdb(path, {SolidLevelSet(LatticeSphere(), opts, path)});
}

class VdbSolid : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("strata_vdb_test_" +
                std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        openvdb::initialize();
    }
    void TearDown() override { fs::remove_all(dir_); }

    openvdb::FloatGrid::Ptr Read(const std::string& path, const std::string& name) {
        openvdb::io::File file(path);
        file.open();
        openvdb::GridBase::Ptr base = file.readGrid(name);
        file.close();
        return openvdb::gridPtrCast<openvdb::FloatGrid>(base);
    }

    fs::path dir_;
};

TEST_F(VdbSolid, SphereLevelSet) {
    const std::string path = (dir_ / "sphere.vdb").string();
    VdbExportOptions opts;
    opts.metadata["crs_wkt"] = "EPSG:2154";
    opts.metadata["origin_x"] = "652000";
    WriteSphereVdb(path, opts);

    openvdb::FloatGrid::Ptr grid = Read(path, "solid");
    ASSERT_TRUE(grid);
    EXPECT_EQ(grid->getGridClass(), openvdb::GRID_LEVEL_SET);
    EXPECT_DOUBLE_EQ(grid->voxelSize()[0], kSpacing / 2);
    EXPECT_EQ(grid->metaValue<std::string>("units"), "m");
    EXPECT_EQ(grid->metaValue<std::string>("crs_wkt"), "EPSG:2154");
    EXPECT_EQ(grid->metaValue<std::string>("origin_x"), "652000");

    openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sample(*grid);
    EXPECT_LT(sample.wsSample(kCentre), 0.0f);
    EXPECT_FLOAT_EQ(sample.wsSample(kCentre + openvdb::Vec3d(3 * kRadius, 0, 0)),
                    grid->background());
    EXPECT_GT(grid->background(), 0.0f);

    // Zero crossing along each axis, both directions: within one spacing of the radius.
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {-1.0, 1.0}) {
            openvdb::Vec3d dir(0.0);
            dir[axis] = sign;
            double crossing = -1;
            for (double r = 0; r < 2 * kRadius; r += 0.01) {
                if (sample.wsSample(kCentre + dir * r) >= 0) {
                    crossing = r;
                    break;
                }
            }
            EXPECT_NEAR(crossing, kRadius, kSpacing) << "axis " << axis << " sign " << sign;
        }
    }
}

// The level set is built from the occupancy grid itself: its inside (value < 0) is exactly the
// rock voxels, each split into 2^3 level-set voxels, an arch's opening included.
TEST_F(VdbSolid, InsideIsExactlyTheRockVoxels) {
    OccupancyGrid g;
    g.nx = 12;
    g.ny = 5;
    g.nz = 8;
    g.voxel = 0.4;
    g.originX = -3.0;
    g.originY = 10.0;
    g.originZ = -1.2;
    g.solid.assign(g.Size(), 0);
    for (int k = 1; k < 7; ++k)
        for (int j = 1; j < 4; ++j)
            for (int i = 1; i < 11; ++i)
                if (k >= 5 || i <= 3 || i >= 8) g.solid[g.Index(i, j, k)] = 1;  // an arch
    const openvdb::FloatGrid::Ptr ls = SolidLevelSet(g, {}, "arch");
    EXPECT_NEAR(ls->voxelSize()[0], g.voxel / 2, 1e-12);
    auto acc = ls->getConstAccessor();
    int inside = 0;
    for (int k = -2; k < 2 * g.nz + 2; ++k)
        for (int j = -2; j < 2 * g.ny + 2; ++j)
            for (int i = -2; i < 2 * g.nx + 2; ++i) {
                // The level-set voxel's centre, and the rock voxel that holds it.
                const openvdb::Vec3d c = ls->indexToWorld(openvdb::Coord(i, j, k));
                const int ri = int(std::floor((c.x() - g.originX) / g.voxel));
                const int rj = int(std::floor((c.y() - g.originY) / g.voxel));
                const int rk = int(std::floor((c.z() - g.originZ) / g.voxel));
                const bool rock = g.At(ri, rj, rk);
                EXPECT_EQ(acc.getValue(openvdb::Coord(i, j, k)) < 0.0f, rock)
                    << i << " " << j << " " << k;
                inside += rock;
            }
    EXPECT_EQ(inside, 8 * int(std::count(g.solid.begin(), g.solid.end(), 1)));
}

TEST_F(VdbSolid, OverwritingLeavesNoTemporaryFiles) {
    const std::string path = (dir_ / "solid.vdb").string();
    const openvdb::GridCPtrVec grids{SolidLevelSet(LatticeSphere(), {}, path)};
    WriteVdb(path, grids);
    // Overwriting an existing file goes through the same temp-and-rename path.
    WriteVdb(path, grids);
    ASSERT_TRUE(Read(path, "solid"));

    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
        names.push_back(e.path().filename().string());
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0], "solid.vdb");
}

TEST_F(VdbSolid, ReadableByVdbPrint) {
    if (std::system("command -v vdb_print > /dev/null 2>&1") != 0) {
        GTEST_SKIP() << "vdb_print is not on PATH (Debian: libopenvdb-tools)";
    }
    const std::string path = (dir_ / "print.vdb").string();
    WriteSphereVdb(path);
    const std::string out = (dir_ / "print.txt").string();
    ASSERT_EQ(std::system(("vdb_print -l '" + path + "' > '" + out + "' 2>&1").c_str()), 0);
    std::ifstream in(out);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("solid"), std::string::npos) << text;
    EXPECT_NE(text.find("level set"), std::string::npos) << text;
}

TEST_F(VdbSolid, ErrorsNameThePath) {
    const std::string bad = (dir_ / "no_such_dir" / "x.vdb").string();
    try {
        WriteSphereVdb(bad);
        FAIL() << "expected strata::Error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), bad);
    }
    EXPECT_THROW(SolidLevelSet(VoxelizeParticles({}, kSpacing), {}, "empty"), Error);
    VdbExportOptions tiny;
    tiny.voxel = kSpacing / 100;
    EXPECT_THROW(SolidLevelSet(LatticeSphere(), tiny, "tiny"), Error);
    EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace strata
