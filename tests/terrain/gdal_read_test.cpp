// Tests for ReadHeightfield: real DEMs, formats, masking, windows, cell sizes and bad input.
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>

#include "src/common/error.h"
#include "src/terrain/gdal_heightfield.h"
#include "src/terrain/heightfield_info.h"
#include "test_rasters.h"
#include "tests/common/expect_error.h"

namespace strata {
namespace {

using test::MakeRaster;
using test::RasterSpec;
using test::TempDir;
using test::TerrainPath;

const std::string kKagwene = TerrainPath("kagwene_cameroon_30m_utm32n.tif");
const std::string kJacksboro = TerrainPath("jacksboro_fault_tn_srtm3.tif");

/// Runs ReadHeightfield, expecting a strata::Error at `path` whose message contains `field`.
void ExpectReadError(const std::string& path, const HeightfieldReadOptions& options,
                     const std::string& field) {
    test::ExpectError([&] { ReadHeightfield(path, options); }, path, field);
}

std::vector<double> Iota(int n, double start = 100.0, double step = 1.5) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[i] = start + step * i;
    return v;
}

size_t CountValid(const Heightfield& hf) {
    size_t n = 0;
    for (uint8_t v : hf.valid) n += v;
    return n;
}

TEST(ReadHeightfield, KagweneUtmDemHasMetricCellsCrsAndMaskedNodata) {
    const Heightfield hf = ReadHeightfield(kKagwene);
    EXPECT_EQ(hf.width, 181);
    EXPECT_EQ(hf.height, 149);
    EXPECT_DOUBLE_EQ(hf.cellSizeX, 30.70955);
    EXPECT_DOUBLE_EQ(hf.cellSizeY, 30.70955);
    EXPECT_FALSE(hf.geo.geographic);
    EXPECT_NE(hf.geo.crsWkt.find("UTM zone 32N"), std::string::npos);
    EXPECT_EQ(hf.geo.geotransform, test::ReadGeotransform(kKagwene));
    EXPECT_EQ(hf.nodata, -9999.0);
    EXPECT_EQ(hf.sourceDataType, "Float32");

    // Independent count of the nodata cells straight from GDAL.
    const std::vector<double> raw = test::ReadBand(kKagwene);
    size_t nodataCells = 0;
    for (double v : raw) nodataCells += v == -9999.0;
    EXPECT_EQ(nodataCells, 5927u);
    EXPECT_EQ(hf.masked.nodata, nodataCells);
    EXPECT_EQ(hf.CellCount() - CountValid(hf), nodataCells);
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        EXPECT_EQ(hf.valid[i] == 0, raw[i] == -9999.0) << i;
        EXPECT_EQ(hf.z[i], float(raw[i])) << i;  // invalid cells keep -9999
    }
}

TEST(ReadHeightfield, GeographicSrtmCellSizeIsConvertedAtTheCentreLatitude) {
    const Heightfield hf = ReadHeightfield(kJacksboro);
    EXPECT_EQ(hf.width, 403);
    EXPECT_EQ(hf.height, 344);
    EXPECT_TRUE(hf.geo.geographic);
    const auto& gt = hf.geo.geotransform;
    const double latitude = gt[3] + 172 * gt[5];
    EXPECT_NEAR(latitude, 36.5896, 1e-3);
    // 3 arc-seconds: ~92.5 m north-south, times ~cos(latitude) east-west (ellipsoid: within 1%).
    EXPECT_NEAR(hf.cellSizeY, 92.5, 0.5);
    EXPECT_NEAR(hf.cellSizeX / hf.cellSizeY, std::cos(latitude * std::numbers::pi / 180), 0.01);
    EXPECT_NEAR(hf.cellSizeX, 74.5, 0.5);
    EXPECT_EQ(CountValid(hf), hf.CellCount());
    EXPECT_NE(DescribeHeightfield(hf).find("degrees at the centre latitude 36.58"),
              std::string::npos)
        << DescribeHeightfield(hf);

    HeightfieldReadOptions options;
    options.metresPerDegree = 111000.0;
    const Heightfield scaled = ReadHeightfield(kJacksboro, options);
    EXPECT_DOUBLE_EQ(scaled.cellSizeY, -gt[5] * 111000.0);
    EXPECT_DOUBLE_EQ(scaled.cellSizeX,
                     gt[1] * 111000.0 * std::cos(latitude * std::numbers::pi / 180));
}

TEST(ReadHeightfield, ProjectedFeetAreConvertedToMetres) {
    TempDir dir;
    RasterSpec spec;
    spec.values = Iota(12);
    spec.geotransform = {{6000000, 100, 0, 2000000, 0, -100}};
    spec.srs = "EPSG:2227";  // NAD83 / California zone 3 (ftUS)
    MakeRaster(dir.File("feet.tif"), "GTiff", spec);
    const Heightfield hf = ReadHeightfield(dir.File("feet.tif"));
    EXPECT_NEAR(hf.cellSizeX, 100 * 1200.0 / 3937.0, 1e-9);
}

TEST(ReadHeightfield, SrcWinCropsAndShiftsTheGeotransform) {
    HeightfieldReadOptions options;
    options.srcWin = {{10, 20, 50, 40}};
    const Heightfield crop = ReadHeightfield(kKagwene, options);
    const Heightfield full = ReadHeightfield(kKagwene);
    ASSERT_EQ(crop.width, 50);
    ASSERT_EQ(crop.height, 40);
    const auto& g = full.geo.geotransform;
    EXPECT_DOUBLE_EQ(crop.geo.geotransform[0], g[0] + 10 * g[1]);
    EXPECT_DOUBLE_EQ(crop.geo.geotransform[3], g[3] + 20 * g[5]);
    EXPECT_EQ(crop.geo.geotransform[1], g[1]);
    EXPECT_EQ(crop.geo.geotransform[5], g[5]);
    for (int row = 0; row < 40; ++row) {
        for (int col = 0; col < 50; ++col) {
            ASSERT_EQ(crop.At(col, row), full.At(col + 10, row + 20));
            ASSERT_EQ(crop.IsValid(col, row), full.IsValid(col + 10, row + 20));
        }
    }
}

TEST(ReadHeightfield, ProjWinMatchesGdalTranslate) {
    TempDir dir;
    const auto g = test::ReadGeotransform(kKagwene);
    // A window a fraction of a cell off the grid, so rounding matters.
    const std::array<double, 4> win = {g[0] + 12.3 * g[1], g[3] + 7.6 * g[5], g[0] + 90.2 * g[1],
                                       g[3] + 101.7 * g[5]};
    HeightfieldReadOptions options;
    options.projWin = win;
    const Heightfield crop = ReadHeightfield(kKagwene, options);

    std::vector<std::string> args = {"-projwin"};
    for (double v : win) args.push_back(std::to_string(v));
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    GDALTranslateOptions* translateOptions = GDALTranslateOptionsNew(argv.data(), nullptr);
    GDALDatasetH src = GDALOpen(kKagwene.c_str(), GA_ReadOnly);
    const std::string refPath = dir.File("ref.tif");
    GDALDatasetH ref = GDALTranslate(refPath.c_str(), src, translateOptions, nullptr);
    ASSERT_NE(ref, nullptr);
    GDALClose(ref);
    GDALClose(src);
    GDALTranslateOptionsFree(translateOptions);

    const Heightfield expected = ReadHeightfield(refPath);
    EXPECT_EQ(crop.width, expected.width);
    EXPECT_EQ(crop.height, expected.height);
    EXPECT_EQ(crop.width, 78);
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(crop.geo.geotransform[i], expected.geo.geotransform[i], 1e-6) << i;
    }
    EXPECT_EQ(crop.z, expected.z);
    EXPECT_EQ(crop.valid, expected.valid);
}

TEST(ReadHeightfield, WindowsOutsideTheRasterOrWithoutGeotransformAreErrors) {
    HeightfieldReadOptions options;
    options.srcWin = {{170, 0, 20, 10}};
    ExpectReadError(kKagwene, options, "srcWin");
    options.srcWin = {{0, 0, 0, 10}};
    ExpectReadError(kKagwene, options, "srcWin");
    options.projWin = {{0, 1, 2, 0}};
    ExpectReadError(kKagwene, options, "not both");
    options.srcWin.reset();
    ExpectReadError(kKagwene, options, "projWin");

    TempDir dir;
    RasterSpec spec;
    spec.values = Iota(12);
    MakeRaster(dir.File("plain.tif"), "GTiff", spec);
    options.projWin = {{0, 3, 2, 0}};
    ExpectReadError(dir.File("plain.tif"), options, "projWin");
}

TEST(ReadHeightfield, IntegerAndDoubleGeoTiffsKeepValuesAndNodata) {
    TempDir dir;
    for (GDALDataType type : {GDT_Int16, GDT_UInt16, GDT_Float64}) {
        RasterSpec spec;
        spec.type = type;
        spec.values = Iota(12, 7, 3);
        spec.values[4] = 0;
        spec.nodata = 0;
        spec.geotransform = {{500000, 10, 0, 100000, 0, -10}};
        spec.srs = "EPSG:32632";
        const std::string path = dir.File(std::string(GDALGetDataTypeName(type)) + ".tif");
        MakeRaster(path, "GTiff", spec);
        const Heightfield hf = ReadHeightfield(path);
        EXPECT_EQ(hf.sourceDataType, GDALGetDataTypeName(type));
        EXPECT_EQ(hf.nodata, 0.0);
        EXPECT_EQ(hf.masked.nodata, 1u);
        EXPECT_EQ(hf.valid[4], 0);
        EXPECT_EQ(hf.cellSizeX, 10.0);
        for (size_t i = 0; i < 12; ++i) EXPECT_EQ(hf.z[i], float(spec.values[i])) << i;
    }
}

TEST(ReadHeightfield, NaNAndAbsurdValuesAreMaskedAndCountedNotUsed) {
    TempDir dir;
    RasterSpec spec;
    spec.values = Iota(12);
    spec.values[1] = std::numeric_limits<double>::quiet_NaN();
    spec.values[2] = 1e38;
    spec.values[3] = -32768 * 1.0;
    MakeRaster(dir.File("holes.tif"), "GTiff", spec);
    HeightfieldReadOptions options;
    options.absurdHeight = 20000;
    const Heightfield hf = ReadHeightfield(dir.File("holes.tif"), options);
    EXPECT_EQ(hf.masked.notFinite, 1u);
    EXPECT_EQ(hf.masked.absurd, 2u);
    EXPECT_EQ(hf.masked.nodata, 0u);
    EXPECT_EQ(CountValid(hf), 9u);
    EXPECT_EQ(hf.z[2], 1e38f);
    EXPECT_NE(DescribeHeightfield(hf).find("invalid cells: 3 of 12 (nodata 0, NaN/infinite 1, "
                                           "absurd 2)"),
              std::string::npos)
        << DescribeHeightfield(hf);
}

TEST(ReadHeightfield, BandSelectionAndBadBandNumbers) {
    TempDir dir;
    RasterSpec spec;
    spec.values = Iota(12);
    spec.bands = 2;
    const std::string path = dir.File("two.tif");
    MakeRaster(path, "GTiff", spec);
    HeightfieldReadOptions options;
    options.band = 2;
    EXPECT_EQ(ReadHeightfield(path, options).z[0], float(spec.values[0] + 1));
    options.band = 3;
    ExpectReadError(path, options, "band 3");
    options.band = 0;
    ExpectReadError(path, options, "band 0");
}

TEST(ReadHeightfield, PngNeedsAVerticalRangeAndIsScaledWithIt) {
    TempDir dir;
    RasterSpec spec;
    spec.type = GDT_UInt16;
    spec.values = {0, 65535, 32768, 1000, 2, 3, 4, 5, 6, 7, 8, 9};
    const std::string path = dir.File("h.png");
    MakeRaster(path, "PNG", spec);
    ExpectReadError(path, {}, "verticalRange");
    HeightfieldReadOptions options;
    options.verticalRange = {{-100.0, 1900.0}};
    const Heightfield hf = ReadHeightfield(path, options);
    EXPECT_EQ(hf.z[0], -100.0f);
    EXPECT_EQ(hf.z[1], 1900.0f);
    EXPECT_FLOAT_EQ(hf.z[2], float(-100.0 + 32768.0 / 65535.0 * 2000.0));
    EXPECT_EQ(hf.cellSizeX, 1.0);
    options.cellSize = 5.0;
    EXPECT_EQ(ReadHeightfield(path, options).cellSizeY, 5.0);

    spec.type = GDT_Byte;
    spec.values[1] = 255;
    MakeRaster(dir.File("h8.png"), "PNG", spec);
    options.verticalRange = {{0.0, 510.0}};
    EXPECT_EQ(ReadHeightfield(dir.File("h8.png"), options).z[1], 510.0f);
}

TEST(ReadHeightfield, SamplePngInTerrainsMatchesItsSourceDem) {
    HeightfieldReadOptions options;
    options.verticalRange = {{236.0, 1076.0}};
    const Heightfield png = ReadHeightfield(TerrainPath("jacksboro_128_uint16.png"), options);
    options.verticalRange.reset();
    options.srcWin = {{0, 0, 128, 128}};
    const Heightfield tif = ReadHeightfield(kJacksboro, options);
    ASSERT_EQ(png.CellCount(), tif.CellCount());
    for (size_t i = 0; i < png.CellCount(); ++i) {
        ASSERT_NEAR(png.z[i], tif.z[i], 840.0 / 65535 / 2 + 1e-4) << i;
    }
    EXPECT_EQ(png.geo.geotransform, tif.geo.geotransform);
    EXPECT_TRUE(png.geo.geographic);
    EXPECT_DOUBLE_EQ(png.cellSizeX, tif.cellSizeX);
}

TEST(ReadHeightfield, EsriAsciiGrid) {
    TempDir dir;
    const std::string path = dir.File("grid.asc");
    std::ofstream(path) << "ncols 4\nnrows 3\nxllcorner 1000\nyllcorner 2000\ncellsize 25\n"
                           "NODATA_value -9999\n"
                           "1 2 3 4\n5 -9999 7 8\n9 10 11 12.5\n";
    const Heightfield hf = ReadHeightfield(path);
    EXPECT_EQ(hf.width, 4);
    EXPECT_EQ(hf.height, 3);
    EXPECT_EQ(hf.cellSizeX, 25.0);
    EXPECT_EQ(hf.geo.geotransform, (std::array<double, 6>{1000, 25, 0, 2075, 0, -25}));
    EXPECT_EQ(hf.nodata, -9999.0);
    EXPECT_EQ(hf.masked.nodata, 1u);
    EXPECT_EQ(hf.valid[5], 0);
    EXPECT_EQ(hf.z[11], 12.5f);
    EXPECT_EQ(hf.At(0, 2), 9.0f);
}

TEST(ReadHeightfield, EnviEhdrAndSrtmHgt) {
    TempDir dir;
    RasterSpec spec;
    spec.type = GDT_Int16;
    spec.values = Iota(12, -20, 7);
    spec.values[7] = -32768;
    spec.nodata = -32768;
    spec.geotransform = {{500000, 30, 0, 100000, 0, -30}};
    spec.srs = "EPSG:32632";
    for (const char* driver : {"ENVI", "EHdr"}) {
        const std::string path = dir.File(std::string(driver) + ".bil");
        MakeRaster(path, driver, spec);
        const Heightfield hf = ReadHeightfield(path);
        EXPECT_EQ(hf.masked.nodata, 1u) << driver;
        EXPECT_EQ(hf.z[3], float(spec.values[3])) << driver;
        EXPECT_EQ(hf.cellSizeY, 30.0) << driver;
        EXPECT_NE(hf.geo.crsWkt.find("UTM zone 32N"), std::string::npos) << driver;
    }

    RasterSpec hgt;
    hgt.type = GDT_Int16;
    hgt.width = hgt.height = 1201;
    hgt.values.assign(1201 * 1201, 250);
    hgt.values[1201 * 600 + 600] = -32768;
    hgt.nodata = -32768;
    hgt.geotransform = {{-85.0 - 0.5 / 1200, 1.0 / 1200, 0, 37.0 + 0.5 / 1200, 0, -1.0 / 1200}};
    hgt.srs = "EPSG:4326";
    MakeRaster(dir.File("N36W085.hgt"), "SRTMHGT", hgt);
    const Heightfield hf = ReadHeightfield(dir.File("N36W085.hgt"));
    EXPECT_EQ(hf.width, 1201);
    EXPECT_TRUE(hf.geo.geographic);
    EXPECT_EQ(hf.masked.nodata, 1u);
    EXPECT_NEAR(hf.cellSizeY, 92.5, 0.5);
    EXPECT_EQ(hf.sourceDataType, "Int16");
}

TEST(ReadHeightfield, BadInputsAreErrorsNamingTheFileAndField) {
    TempDir dir;
    ExpectReadError(dir.File("missing.tif"), {}, "not found");

    std::ofstream(dir.File("garbage.tif")) << "this is not a raster";
    ExpectReadError(dir.File("garbage.tif"), {}, "cannot read as a raster");

    RasterSpec spec;
    spec.values.assign(12, -9999);
    spec.nodata = -9999;
    MakeRaster(dir.File("empty.tif"), "GTiff", spec);
    ExpectReadError(dir.File("empty.tif"), {}, "no valid cells");

    std::ofstream(dir.File("zero.asc"))
        << "ncols 0\nnrows 0\nxllcorner 0\nyllcorner 0\ncellsize 1\n";
    ExpectReadError(dir.File("zero.asc"), {}, "raster");

    spec.values = Iota(12);
    spec.geotransform = {{0, 2e5, 0, 0, 0, -1}};
    MakeRaster(dir.File("cell.tif"), "GTiff", spec);
    ExpectReadError(dir.File("cell.tif"), {}, "cell size");
    for (const char* cell : {"0", "nan", "1e9"}) {
        const std::string path = dir.File(std::string("cell_") + cell + ".asc");
        std::ofstream(path) << "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize " << cell
                            << "\n1 2\n3 4\n";
        ExpectReadError(path, {}, "cell size");
    }
    HeightfieldReadOptions options;
    options.cellSize = std::nan("");
    ExpectReadError(dir.File("cell.tif"), options, "cellSize");

    options = {};
    options.verticalRange = {{0, 1}};
    ExpectReadError(kKagwene, options, "verticalRange");

    options = {};
    options.absurdHeight = -1;
    ExpectReadError(kKagwene, options, "absurdHeight");
}

// fuzz_gdal's out-of-memory finding: a 430-byte TIFF declaring 65,529 pixel-interleaved bands
// in strips of 32,772 x 1 cells, for which GDAL allocated a 4 GiB block to read band 1. The
// kept fuzz input is an 11-byte harness header (flags, extension, band, metres per degree)
// followed by the file.
TEST(ReadHeightfield, BlocksNoFileOfThisSizeCouldHoldAreRefusedBeforeReading) {
    std::string finding;
    for (const auto& e : std::filesystem::directory_iterator(STRATA_GDAL_FUZZ_REGRESSIONS_DIR))
        if (e.path().filename().string().rfind("gdal-oom-", 0) == 0) finding = e.path().string();
    ASSERT_FALSE(finding.empty()) << "the kept fuzz input is missing";
    std::ifstream in(finding, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GT(bytes.size(), 11u);
    TempDir dir;
    const std::string path = dir.File("blocks.tif");
    std::ofstream(path, std::ios::binary) << bytes.substr(11);
    ExpectReadError(path, {}, "malformed");
}

TEST(DescribeHeightfield, NamesSizeCellSizeCrsGeotransformRangeAndNodata) {
    const std::string text = DescribeHeightfield(ReadHeightfield(kKagwene));
    for (const char* part :
         {"size: 181 x 149 cells", "cell size: 30.70955 x 30.70955 m",
          "CRS: WGS 84 / UTM zone 32N (projected)", "geotransform: 580440.385053, 30.70955, 0, ",
          "height range: 1165 .. 2062 m", "nodata: -9999", "invalid cells: 5927 of 26969"}) {
        EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
    }
}

}  // namespace
}  // namespace strata
