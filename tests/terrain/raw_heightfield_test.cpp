// Tests for raw .r16/.r32 heightfields, height masking and quantisation (no GDAL involved).
#include "src/terrain/raw_heightfield.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "src/common/error.h"
#include "test_rasters.h"
#include "tests/common/expect_error.h"

namespace strata {
namespace {

using test::TempDir;

Heightfield Ramp(int width, int height) {
    Heightfield hf;
    hf.width = width;
    hf.height = height;
    for (int i = 0; i < width * height; ++i) hf.z.push_back(100.0f + 0.37f * float(i));
    hf.valid.assign(hf.CellCount(), 1);
    hf.cellSizeX = hf.cellSizeY = 2.5;
    return hf;
}

using test::ExpectError;

TEST(RawHeightfield, R32RoundTripIsBitExactAndInvalidCellsComeBackInvalid) {
    TempDir dir;
    Heightfield hf = Ramp(7, 5);
    hf.z[3] = -1234.5678f;
    hf.valid[8] = 0;
    WriteRawHeightfield(hf, dir.File("t.r32"));
    EXPECT_EQ(dir.Names(), std::vector<std::string>{"t.r32"});
    const Heightfield back = ReadRawHeightfield(dir.File("t.r32"), 7, 5, 2.5);
    ASSERT_EQ(back.CellCount(), hf.CellCount());
    EXPECT_EQ(back.cellSizeX, 2.5);
    EXPECT_EQ(back.sourceDataType, "Float32");
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        EXPECT_EQ(back.valid[i], hf.valid[i]) << i;
        if (hf.valid[i]) {
            EXPECT_EQ(std::memcmp(&back.z[i], &hf.z[i], 4), 0) << i;
        }
    }
    EXPECT_TRUE(std::isnan(back.z[8]));
    EXPECT_EQ(back.masked.notFinite, 1u);
}

TEST(RawHeightfield, R32IsLittleEndianRowMajor) {
    TempDir dir;
    const float values[2] = {1.0f, -2.0f};  // 0x3f800000, 0xc0000000
    const unsigned char bytes[8] = {0, 0, 0x80, 0x3f, 0, 0, 0, 0xc0};
    std::ofstream(dir.File("le.r32"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes), 8);
    const Heightfield hf = ReadRawHeightfield(dir.File("le.r32"), 2, 1, 1.0);
    EXPECT_EQ(hf.z[0], values[0]);
    EXPECT_EQ(hf.z[1], values[1]);
}

TEST(RawHeightfield, R16RoundTripIsWithinHalfAQuantisationStep) {
    TempDir dir;
    const Heightfield hf = Ramp(9, 6);
    WriteRawHeightfield(hf, dir.File("t.r16"));
    const HeightRange range = ResolveQuantisationRange(hf, std::nullopt, 65535, "x");
    EXPECT_EQ(range.first, hf.z.front());
    EXPECT_EQ(range.second, hf.z.back());
    const Heightfield back = ReadRawHeightfield(dir.File("t.r16"), 9, 6, 2.5, range);
    const double step = (range.second - range.first) / 65535;
    for (size_t i = 0; i < hf.CellCount(); ++i) {
        EXPECT_NEAR(back.z[i], hf.z[i], step / 2 + 1e-4) << i;
    }
    EXPECT_EQ(back.z.front(), hf.z.front());
    EXPECT_EQ(back.sourceDataType, "UInt16");
}

TEST(RawHeightfield, R16WithHolesKeepsZeroForThemAndMapsTheMinimumToOne) {
    Heightfield hf = Ramp(4, 4);
    hf.valid[5] = 0;
    const HeightRange range = ResolveQuantisationRange(hf, std::nullopt, 65535, "x");
    const std::vector<uint16_t> q = QuantiseHeights(hf, range, 65535);
    EXPECT_EQ(q[5], 0);
    EXPECT_EQ(q[0], 1);
    EXPECT_EQ(q[15], 65535);
    size_t clamped = 99;
    QuantiseHeights(hf, {hf.z[2], hf.z[12]}, 65535, &clamped);
    EXPECT_EQ(clamped, 3u + 3u);  // 0, 1 below; 2 at 0, kept for the hole; 13, 14, 15 above
}

TEST(RawHeightfield, DecodingBytesInMemoryReadsWhatTheFileReads) {
    TempDir dir;
    const std::string r32 = dir.File("t.r32");
    Heightfield hf = Ramp(3, 2);
    hf.valid[4] = 0;
    WriteRawHeightfield(hf, r32);
    std::ifstream in(r32, std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    const Heightfield fromFile = ReadRawHeightfield(r32, 3, 2, 2.5);
    const Heightfield fromMemory = DecodeRawHeightfield(bytes, r32, 3, 2, 2.5);
    EXPECT_EQ(std::memcmp(fromMemory.z.data(), fromFile.z.data(), 4 * 4), 0);  // NaN at 4
    EXPECT_EQ(fromMemory.valid, fromFile.valid);
    EXPECT_EQ(fromMemory.masked.notFinite, 1u);
    EXPECT_EQ(fromMemory.sourcePath, r32);
    ExpectError([&] { DecodeRawHeightfield(bytes.substr(1), r32, 3, 2, 2.5); }, r32, "23 bytes");
    ExpectError([&] { DecodeRawHeightfield(bytes, "t.raw", 3, 2, 2.5); }, "t.raw", ".r16 or .r32");
}

TEST(RawHeightfield, BadRawInputsAreErrorsNamingTheFileAndField) {
    TempDir dir;
    const std::string r16 = dir.File("t.r16");
    WriteRawHeightfield(Ramp(4, 4), r16);
    ExpectError([&] { ReadRawHeightfield(r16, 4, 4, 1.0); }, r16, "verticalRange");
    ExpectError([&] { ReadRawHeightfield(r16, 4, 5, 1.0, HeightRange{0, 1}); }, r16, "rawWidth");
    ExpectError([&] { ReadRawHeightfield(r16, 0, 4, 1.0, HeightRange{0, 1}); }, r16, "rawWidth");
    ExpectError(
        [&] {
            ReadRawHeightfield(r16, 4, 4, 1.0, HeightRange{5, 1});
        },
        r16, "verticalRange");
    for (double cell : {0.0, -1.0, std::nan(""), 2e5}) {
        ExpectError(
            [&] {
                ReadRawHeightfield(r16, 4, 4, cell, HeightRange{0, 1});
            },
            r16, "rawCellSize");
    }
    const std::string r32 = dir.File("t.r32");
    WriteRawHeightfield(Ramp(4, 4), r32);
    ExpectError(
        [&] {
            ReadRawHeightfield(r32, 4, 4, 1.0, HeightRange{0, 1});
        },
        r32, "verticalRange");
    const std::string missing = dir.File("missing.r32");
    ExpectError([&] { ReadRawHeightfield(missing, 4, 4, 1.0); }, missing, "not found");
    const std::string wrongName = dir.File("t.raw");
    ExpectError([&] { ReadRawHeightfield(wrongName, 4, 4, 1.0); }, wrongName, ".r16 or .r32");
    ExpectError([&] { WriteRawHeightfield(Ramp(2, 2), wrongName); }, wrongName, ".r16 or .r32");
}

TEST(RawHeightfield, AllInvalidRawFileIsAnError) {
    TempDir dir;
    Heightfield hf = Ramp(3, 3);
    const std::string path = dir.File("nan.r32");
    hf.valid.assign(9, 0);
    hf.valid[0] = 1;
    hf.z[0] = std::numeric_limits<float>::quiet_NaN();
    WriteRawHeightfield(hf, path);
    ExpectError([&] { ReadRawHeightfield(path, 3, 3, 1.0); }, path, "no valid cells");
}

TEST(RawHeightfield, WriteRefusesToOverwriteItsSource) {
    TempDir dir;
    const std::string path = dir.File("t.r32");
    WriteRawHeightfield(Ramp(3, 3), path);
    const Heightfield hf = ReadRawHeightfield(path, 3, 3, 1.0);
    ExpectError([&] { WriteRawHeightfield(hf, path); }, path, "refusing to overwrite");
}

TEST(ConvertAndMaskHeights, NaNAndAbsurdCellsAreMaskedCountedAndKeepTheirRawValue) {
    Heightfield hf = Ramp(3, 2);
    hf.z[1] = std::numeric_limits<float>::quiet_NaN();
    hf.z[2] = 1e38f;
    hf.z[3] = -25000.0f;
    hf.z[4] = std::numeric_limits<float>::infinity();
    ConvertAndMaskHeights(hf, 2.0, 10.0, 20000.0);
    EXPECT_EQ(hf.masked.notFinite, 2u);
    EXPECT_EQ(hf.masked.absurd, 2u);
    EXPECT_EQ(hf.valid, (std::vector<uint8_t>{1, 0, 0, 0, 0, 1}));
    EXPECT_EQ(hf.z[2], 1e38f);
    EXPECT_EQ(hf.z[3], -25000.0f);
    EXPECT_FLOAT_EQ(hf.z[0], 2 * 100.0f + 10);
}

}  // namespace
}  // namespace strata
