// Tests for WriteHeightfield / WriteFloatMask: round trips, quantising, atomic, no overwrite.
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/common/error.h"
#include "src/terrain/gdal_heightfield.h"
#include "test_rasters.h"
#include "tests/common/expect_error.h"

namespace strata {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using test::TerrainPath;
using Names = std::vector<std::string>;

const std::string kKagwene = TerrainPath("kagwene_cameroon_30m_utm32n.tif");

using test::ExpectError;

std::string FileBytes(const std::string& path) {
    std::ostringstream bytes;
    bytes << std::ifstream(path, std::ios::binary).rdbuf();
    return bytes.str();
}

struct BandInfo {
    std::string projection;
    std::optional<double> nodata;
    std::string compression;
    int blockX = 0;
};

BandInfo Inspect(const std::string& path) {
    BandInfo info;
    GDALDataset* ds = GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY);
    if (ds == nullptr) {
        ADD_FAILURE() << "cannot open " << path;
        return info;
    }
    info.projection = ds->GetProjectionRef();
    int has = 0;
    const double nodata = ds->GetRasterBand(1)->GetNoDataValue(&has);
    if (has) info.nodata = nodata;
    const char* compression = ds->GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE");
    info.compression = compression ? compression : "";
    int blockY = 0;
    ds->GetRasterBand(1)->GetBlockSize(&info.blockX, &blockY);
    GDALClose(ds);
    return info;
}

/// A copy of the Kagwene DEM in `dir`, read back (so hf.sourcePath is in the temp directory).
Heightfield KagweneCopy(const TempDir& dir, const std::string& name = "input.tif") {
    fs::copy_file(kKagwene, dir.File(name));
    return ReadHeightfield(dir.File(name));
}

// GDAL's progress reaches the caller: rising fractions ending at 1, and the same bytes as a
// write without it; a progress that says stop cancels the write, which throws and leaves no file.
TEST(WriteHeightfield, ReportsGdalProgressAndCancelsOnFalse) {
    TempDir dir;
    const Heightfield hf = ReadHeightfield(kKagwene);
    std::vector<double> fractions;
    const WriteProgressFn record = [&](double f) {
        fractions.push_back(f);
        return true;
    };
    HeightfieldWriteOptions options;
    options.progress = record;
    WriteHeightfield(hf, dir.File("with.tif"), options);
    WriteHeightfield(hf, dir.File("without.tif"));
    ASSERT_FALSE(fractions.empty());
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    EXPECT_EQ(FileBytes(dir.File("with.tif")), FileBytes(dir.File("without.tif")));

    fractions.clear();
    WriteFloatMask(hf, hf.z, dir.File("mask.tif"), -9999.0f, record);
    ASSERT_FALSE(fractions.empty());
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);

    options.progress = [](double) { return false; };
    ExpectError([&] { WriteHeightfield(hf, dir.File("stopped.tif"), options); },
                dir.File("stopped.tif"), "cannot write as GTiff");
    Names left;
    for (const auto& entry : fs::directory_iterator(dir.File("")))
        left.push_back(entry.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (Names{"mask.tif", "with.tif", "without.tif"}));
}

TEST(WriteHeightfield, Float32GeoTiffRoundTripIsBitExact) {
    TempDir dir;
    const Heightfield hf = ReadHeightfield(kKagwene);
    const HeightfieldWriteReport report = WriteHeightfield(hf, dir.File("out.tif"));
    EXPECT_EQ(report.format, "GTiff");
    EXPECT_FALSE(report.quantised);
    EXPECT_EQ(report.path, dir.File("out.tif"));
    EXPECT_EQ(report.rangeMin, 1165.0);
    EXPECT_EQ(report.rangeMax, 2062.0);
    EXPECT_EQ(dir.Names(), Names{"out.tif"});  // no temporary or sidecar left

    const std::vector<float> in = test::ReadBandFloat32(kKagwene);
    const std::vector<float> out = test::ReadBandFloat32(dir.File("out.tif"));
    ASSERT_EQ(in.size(), out.size());
    EXPECT_EQ(std::memcmp(in.data(), out.data(), in.size() * sizeof(float)), 0);
    EXPECT_EQ(test::ReadGeotransform(dir.File("out.tif")), test::ReadGeotransform(kKagwene));
    const BandInfo a = Inspect(kKagwene), b = Inspect(dir.File("out.tif"));
    EXPECT_EQ(a.projection, b.projection);
    EXPECT_EQ(b.nodata, -9999.0);
    EXPECT_EQ(b.compression, "DEFLATE");
    EXPECT_EQ(b.blockX, 256);  // tiled

    // And reading it again gives the same heightfield.
    const Heightfield back = ReadHeightfield(dir.File("out.tif"));
    EXPECT_EQ(back.geo.crsWkt, hf.geo.crsWkt);
    EXPECT_EQ(back.valid, hf.valid);
    EXPECT_EQ(back.cellSizeX, hf.cellSizeX);
}

TEST(WriteHeightfield, CreationOptionsOverrideTheDefaults) {
    TempDir dir;
    HeightfieldWriteOptions options;
    options.creationOptions = {"COMPRESS=LZW", "TILED=NO"};
    WriteHeightfield(ReadHeightfield(kKagwene), dir.File("lzw.tif"), options);
    const BandInfo info = Inspect(dir.File("lzw.tif"));
    EXPECT_EQ(info.compression, "LZW");
    EXPECT_EQ(info.blockX, 181);
    options.creationOptions = {"COMPRESS"};
    ExpectError([&] { WriteHeightfield(ReadHeightfield(kKagwene), dir.File("x.tif"), options); },
                dir.File("x.tif"), "NAME=VALUE");
}

TEST(WriteHeightfield, SixteenBitPngIsQuantisedOverTheReportedRange) {
    TempDir dir;
    const Heightfield hf = ReadHeightfield(kKagwene);
    const std::string path = dir.File("out.png");
    const HeightfieldWriteReport report = WriteHeightfield(hf, path);
    EXPECT_EQ(report.format, "PNG");
    EXPECT_TRUE(report.quantised);
    EXPECT_EQ(report.nodata, 0.0);  // the DEM has holes: 0 is kept for them
    EXPECT_EQ(report.rangeMax, 2062.0);
    EXPECT_LT(report.rangeMin, 1165.0);
    EXPECT_EQ(report.clampedCells, 0u);
    EXPECT_EQ(dir.Names(), (Names{"out.png", "out.png.aux.xml"}));

    HeightfieldReadOptions options;
    options.verticalRange = {{report.rangeMin, report.rangeMax}};
    const Heightfield back = ReadHeightfield(path, options);
    EXPECT_EQ(back.sourceDataType, "UInt16");
    EXPECT_EQ(back.valid, hf.valid);
    const double step = (report.rangeMax - report.rangeMin) / 65535;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        if (hf.valid[i]) {
            ASSERT_NEAR(back.z[i], hf.z[i], step / 2 + 1e-3) << i;
        }
    }
    EXPECT_EQ(back.geo.geotransform, hf.geo.geotransform);
    EXPECT_NE(back.geo.crsWkt.find("UTM zone 32N"), std::string::npos);
}

TEST(WriteHeightfield, PngWithAGivenRangeClampsAndCountsCellsOutsideIt) {
    TempDir dir;
    HeightfieldWriteOptions options;
    options.range = {{1200.0, 2000.0}};
    const Heightfield hf = ReadHeightfield(kKagwene);
    const HeightfieldWriteReport report = WriteHeightfield(hf, dir.File("c.png"), options);
    EXPECT_EQ(report.rangeMin, 1200.0);
    EXPECT_EQ(report.rangeMax, 2000.0);
    size_t outside = 0;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        // 1200 itself would be 0, which is kept for the DEM's holes.
        outside += hf.valid[i] && (hf.z[i] <= 1200.0f || hf.z[i] > 2000.0f);
    }
    EXPECT_GT(outside, 0u);
    EXPECT_EQ(report.clampedCells, outside);
    options.range = {{5.0, 5.0}};
    ExpectError([&] { WriteHeightfield(hf, dir.File("d.png"), options); }, dir.File("d.png"),
                "range");
}

TEST(WriteHeightfield, R16AndR32RoundTrip) {
    TempDir dir;
    const Heightfield hf = ReadHeightfield(kKagwene);
    const HeightfieldWriteReport r32 = WriteHeightfield(hf, dir.File("t.r32"));
    EXPECT_EQ(r32.format, "r32");
    HeightfieldReadOptions options;
    options.rawWidth = hf.width;
    options.rawHeight = hf.height;
    options.rawCellSize = hf.cellSizeX;
    const Heightfield back32 = ReadHeightfield(dir.File("t.r32"), options);
    EXPECT_EQ(back32.valid, hf.valid);
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        if (hf.valid[i]) {
            ASSERT_EQ(back32.z[i], hf.z[i]) << i;
        }
    }

    const HeightfieldWriteReport r16 = WriteHeightfield(hf, dir.File("t.r16"));
    EXPECT_EQ(r16.format, "r16");
    EXPECT_TRUE(r16.quantised);
    options.verticalRange = {{r16.rangeMin, r16.rangeMax}};
    const Heightfield back16 = ReadHeightfield(dir.File("t.r16"), options);
    const double step = (r16.rangeMax - r16.rangeMin) / 65535;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        if (hf.valid[i]) {
            ASSERT_NEAR(back16.z[i], hf.z[i], step / 2 + 1e-3) << i;
        }
    }
    EXPECT_EQ(back16.cellSizeX, hf.cellSizeX);
    EXPECT_EQ(dir.Names(), (Names{"t.r16", "t.r32"}));
}

TEST(WriteHeightfield, AsciiGridByExtension) {
    TempDir dir;
    Heightfield hf = ReadHeightfield(kKagwene);
    const HeightfieldWriteReport report = WriteHeightfield(hf, dir.File("k.asc"));
    EXPECT_EQ(report.format, "AAIGrid");
    EXPECT_EQ(dir.Names(), (Names{"k.asc", "k.prj"}));
    const Heightfield back = ReadHeightfield(dir.File("k.asc"));
    EXPECT_EQ(back.valid, hf.valid);
    EXPECT_EQ(back.nodata, -9999.0);
    for (size_t i = 0; i < hf.CellCount(); ++i) ASSERT_NEAR(back.z[i], hf.z[i], 1e-3) << i;
}

TEST(WriteHeightfield, RefusesToOverwriteTheInputUnderAnyName) {
    TempDir dir;
    const Heightfield hf = KagweneCopy(dir);
    const std::string before = FileBytes(dir.File("input.tif"));
    for (const std::string& alias : {dir.File("input.tif"), dir.File("./input.tif")}) {
        ExpectError([&] { WriteHeightfield(hf, alias); }, alias, "refusing to overwrite");
        ExpectError([&] { WriteFloatMask(hf, hf.z, alias); }, alias, "refusing to overwrite");
    }
    EXPECT_EQ(FileBytes(dir.File("input.tif")), before);
    EXPECT_EQ(dir.Names(), Names{"input.tif"});
}

TEST(WriteHeightfield, FailedWritesLeaveNoFileBehind) {
    TempDir dir;
    const Heightfield hf = KagweneCopy(dir);
    const std::string out = dir.File("out.tif");
    HeightfieldWriteOptions options;
    options.creationOptions = {"BLOCKXSIZE=7"};  // GTiff creates the file, then fails
    ExpectError([&] { WriteHeightfield(hf, out, options); }, out, "TileWidth");
    options.creationOptions = {"COMPRESS=JPEG"};  // fails while writing the data
    ExpectError([&] { WriteHeightfield(hf, out, options); }, out, "JPEG");
    options = {};
    options.creationOptions = {"ZLEVEL=99"};
    ExpectError([&] { WriteHeightfield(hf, dir.File("out.png"), options); }, dir.File("out.png"),
                "ZLEVEL");
    options = {};
    options.format = "NoSuchDriver";
    ExpectError([&] { WriteHeightfield(hf, out, options); }, out, "NoSuchDriver");
    ExpectError([&] { WriteHeightfield(hf, dir.File("N00E000.hgt")); }, dir.File("N00E000.hgt"),
                "SRTMHGT");
    ExpectError([&] { WriteHeightfield(hf, dir.File("none/out.tif")); }, dir.File("none/out.tif"),
                "does not exist");
    EXPECT_EQ(dir.Names(), Names{"input.tif"});

    // A failure leaves an existing output untouched.
    WriteHeightfield(hf, out);
    const std::string before = FileBytes(out);
    options = {};
    options.creationOptions = {"BLOCKXSIZE=7"};
    EXPECT_THROW(WriteHeightfield(hf, out, options), Error);
    EXPECT_EQ(FileBytes(out), before);
    EXPECT_EQ(dir.Names(), (Names{"input.tif", "out.tif"}));
}

TEST(WriteHeightfield, MalformedHeightfieldIsAnError) {
    TempDir dir;
    Heightfield hf;
    ExpectError([&] { WriteHeightfield(hf, dir.File("a.tif")); }, dir.File("a.tif"), "empty");
    hf.width = hf.height = 2;
    hf.z.assign(3, 1.0f);
    hf.valid.assign(4, 1);
    ExpectError([&] { WriteHeightfield(hf, dir.File("a.tif")); }, dir.File("a.tif"), "cells");
    EXPECT_TRUE(dir.Names().empty());
}

TEST(WriteFloatMask, KeepsGeoreferencingAndPutsNodataOnInvalidCells) {
    TempDir dir;
    const Heightfield hf = ReadHeightfield(kKagwene);
    std::vector<float> values(hf.CellCount());
    for (size_t i = 0; i < values.size(); ++i) values[i] = 0.25f * float(i % 7);
    WriteFloatMask(hf, values, dir.File("mask.tif"), -1.0f);
    EXPECT_EQ(dir.Names(), Names{"mask.tif"});
    const std::vector<float> back = test::ReadBandFloat32(dir.File("mask.tif"));
    for (size_t i = 0; i < values.size(); ++i) {
        ASSERT_EQ(back[i], hf.valid[i] ? values[i] : -1.0f) << i;
    }
    EXPECT_EQ(test::ReadGeotransform(dir.File("mask.tif")), hf.geo.geotransform);
    const BandInfo info = Inspect(dir.File("mask.tif"));
    EXPECT_EQ(info.nodata, -1.0);
    EXPECT_EQ(info.compression, "DEFLATE");
    EXPECT_EQ(info.projection, Inspect(kKagwene).projection);
    values.pop_back();
    ExpectError([&] { WriteFloatMask(hf, values, dir.File("bad.tif")); }, dir.File("bad.tif"),
                "mask has");
}

}  // namespace
}  // namespace strata
