// Tests of the OpenVDB solid export: level-set class, signs, surface position, file hygiene.
#include "src/export/vdb_solid.h"

#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>
#include <unistd.h>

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
Points LatticeSphere() {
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
    WriteSolidVdb(path, LatticeSphere(), kSpacing, nullptr, opts);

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

TEST_F(VdbSolid, FluidGridAndNoTemporaryFiles) {
    const std::string path = (dir_ / "both.vdb").string();
    Points fluid;
    for (int i = 0; i < 10; ++i) fluid.push_back({float(200 + 0.5 * i), 0.0f, 0.0f});
    WriteSolidVdb(path, LatticeSphere(), kSpacing, &fluid, VdbExportOptions{});
    // Overwriting an existing file goes through the same temp-and-rename path.
    WriteSolidVdb(path, LatticeSphere(), kSpacing, &fluid, VdbExportOptions{});

    openvdb::FloatGrid::Ptr f = Read(path, "fluid");
    ASSERT_TRUE(f);
    EXPECT_EQ(f->getGridClass(), openvdb::GRID_LEVEL_SET);
    openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sample(*f);
    EXPECT_LT(sample.wsSample(openvdb::Vec3d(202, 0, 0)), 0.0f);
    EXPECT_GT(sample.wsSample(openvdb::Vec3d(202, 3, 0)), 0.0f);

    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
        names.push_back(e.path().filename().string());
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0], "both.vdb");
}

TEST_F(VdbSolid, ReadableByVdbPrint) {
    if (std::system("command -v vdb_print > /dev/null 2>&1") != 0) {
        GTEST_SKIP() << "vdb_print is not on PATH (Debian: libopenvdb-tools)";
    }
    const std::string path = (dir_ / "print.vdb").string();
    WriteSolidVdb(path, LatticeSphere(), kSpacing, nullptr, VdbExportOptions{});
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
        WriteSolidVdb(bad, LatticeSphere(), kSpacing, nullptr, VdbExportOptions{});
        FAIL() << "expected strata::Error";
    } catch (const Error& e) {
        EXPECT_EQ(e.where(), bad);
    }
    EXPECT_THROW(WriteSolidVdb((dir_ / "e.vdb").string(), {}, kSpacing, nullptr, {}), Error);
    VdbExportOptions tiny;
    tiny.voxel = kSpacing / 100;
    EXPECT_THROW(WriteSolidVdb((dir_ / "t.vdb").string(), LatticeSphere(), kSpacing, nullptr, tiny),
                 Error);
    EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace strata
