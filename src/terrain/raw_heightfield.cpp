// Raw .r16/.r32 heightfields plus the height masking and quantisation shared with GDAL I/O.
#include "src/terrain/raw_heightfield.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "src/common/atomic_file.h"
#include "src/common/error.h"
#include "src/common/format_number.h"

namespace strata {

namespace fs = std::filesystem;

namespace {

/// Significant digits of the numbers in error messages: enough to tell two nearby values apart.
constexpr int kMessageDigits = 10;

constexpr double kMaxCellSize = 100000.0;  // 100 km
constexpr unsigned kMaxR16 = 65535;

/// The extension of `path`, lower case (".r16").
std::string LowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

}  // namespace

bool IsRawHeightfieldPath(const std::string& path) {
    const std::string ext = LowerExtension(path);
    return ext == ".r16" || ext == ".r32";
}

bool IsR16(const std::string& path) {
    if (!IsRawHeightfieldPath(path))
        throw Error(path, "a raw heightfield's name must end in .r16 or .r32");
    return LowerExtension(path) == ".r16";
}

void CheckCellSize(double cellSize, const std::string& field, const std::string& where) {
    if (!(cellSize > 0.0 && cellSize <= kMaxCellSize)) {
        throw Error(where, field + " " + FormatNumber(cellSize, kMessageDigits) +
                               " m is not a usable cell size (must be > 0 and <= 100 km)");
    }
}

void CheckHeightRange(const HeightRange& range, const std::string& field,
                      const std::string& where) {
    if (!(std::isfinite(range.first) && std::isfinite(range.second) &&
          range.first < range.second)) {
        throw Error(where, field + " (" + FormatNumber(range.first, kMessageDigits) + ", " +
                               FormatNumber(range.second, kMessageDigits) +
                               ") must be finite with min < max");
    }
}

void CheckHeightfieldShape(const Heightfield& hf, const std::string& where) {
    if (hf.width <= 0 || hf.height <= 0) {
        throw Error(where, "heightfield size " + std::to_string(hf.width) + " x " +
                               std::to_string(hf.height) + " is empty");
    }
    if (hf.z.size() != hf.CellCount() || hf.valid.size() != hf.CellCount()) {
        throw Error(where, "heightfield holds " + std::to_string(hf.z.size()) + " heights and " +
                               std::to_string(hf.valid.size()) + " validity flags for " +
                               std::to_string(hf.CellCount()) + " cells");
    }
}

void ConvertAndMaskHeights(Heightfield& hf, double scale, double offset, double absurdHeight) {
    if (!(absurdHeight > 0.0)) {
        throw Error(hf.sourcePath,
                    "absurdHeight " + FormatNumber(absurdHeight, kMessageDigits) + " must be > 0");
    }
    const bool identity = scale == 1.0 && offset == 0.0;
    for (size_t i = 0; i < hf.z.size(); ++i) {
        if (!hf.valid[i]) continue;
        const double h = identity ? double(hf.z[i]) : double(hf.z[i]) * scale + offset;
        if (!std::isfinite(h)) {
            hf.valid[i] = 0;
            ++hf.masked.notFinite;
        } else if (std::abs(h) > absurdHeight) {
            hf.valid[i] = 0;
            ++hf.masked.absurd;
        } else if (!identity) {
            hf.z[i] = static_cast<float>(h);
        }
    }
    if (std::find(hf.valid.begin(), hf.valid.end(), uint8_t{1}) == hf.valid.end()) {
        throw Error(hf.sourcePath, "no valid cells: all " + std::to_string(hf.CellCount()) +
                                       " cells are nodata (" + std::to_string(hf.masked.nodata) +
                                       "), NaN/infinite (" + std::to_string(hf.masked.notFinite) +
                                       ") or beyond absurdHeight " +
                                       FormatNumber(absurdHeight, kMessageDigits) + " m (" +
                                       std::to_string(hf.masked.absurd) + ")");
    }
}

namespace {

/// The size in bytes of a width x height raw file at `path` (.r16 or .r32) after checking the
/// settings it is read with; throws strata::Error(path) naming the first bad one.
size_t RawByteCount(const std::string& path, int width, int height, double cellSize,
                    const std::optional<HeightRange>& verticalRange) {
    const bool r16 = IsR16(path);
    if (width <= 0 || height <= 0) {
        throw Error(path, "rawWidth x rawHeight (" + std::to_string(width) + " x " +
                              std::to_string(height) +
                              ") must be given, and positive, for a raw heightfield");
    }
    CheckCellSize(cellSize, "rawCellSize", path);
    if (r16 && !verticalRange) {
        throw Error(path, "verticalRange (min, max height in metres) is required for a .r16 file");
    }
    if (verticalRange && !r16) {
        throw Error(path, "verticalRange applies to .r16 files; a .r32 file holds metres");
    }
    if (verticalRange) CheckHeightRange(*verticalRange, "verticalRange", path);
    return size_t(width) * size_t(height) * (r16 ? 2 : 4);
}

Error WrongSize(const std::string& path, int width, int height, uintmax_t actual, size_t expected) {
    return Error(path, "file has " + std::to_string(actual) + " bytes, but rawWidth x rawHeight " +
                           std::to_string(width) + " x " + std::to_string(height) + " needs " +
                           std::to_string(expected));
}

}  // namespace

Heightfield ReadRawHeightfield(const std::string& path, int width, int height, double cellSize,
                               std::optional<HeightRange> verticalRange, double absurdHeight) {
    IsR16(path);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(path, "file not found");
    const size_t expected = RawByteCount(path, width, height, cellSize, verticalRange);
    const uintmax_t actual = fs::file_size(path, ec);
    if (ec || actual != expected) throw WrongSize(path, width, height, actual, expected);
    std::string bytes(expected, '\0');
    std::ifstream in(path, std::ios::binary);
    if (!in.read(bytes.data(), std::streamsize(expected))) {
        throw Error(path, "cannot read the file");
    }
    return DecodeRawHeightfield(bytes, path, width, height, cellSize, verticalRange, absurdHeight);
}

Heightfield DecodeRawHeightfield(std::string_view bytes, const std::string& path, int width,
                                 int height, double cellSize,
                                 std::optional<HeightRange> verticalRange, double absurdHeight) {
    const bool r16 = IsR16(path);
    const size_t expected = RawByteCount(path, width, height, cellSize, verticalRange);
    if (bytes.size() != expected) throw WrongSize(path, width, height, bytes.size(), expected);
    Heightfield hf;
    hf.width = width;
    hf.height = height;
    const size_t bytesPerCell = r16 ? 2 : 4;
    hf.z.resize(hf.CellCount());
    for (size_t i = 0; i < hf.z.size(); ++i) {
        const auto* b = reinterpret_cast<const unsigned char*>(&bytes[i * bytesPerCell]);
        if (r16) {
            hf.z[i] = float(unsigned(b[0]) | unsigned(b[1]) << 8);
        } else {
            const uint32_t bits =
                uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
            std::memcpy(&hf.z[i], &bits, sizeof bits);
        }
    }
    hf.valid.assign(hf.CellCount(), 1);
    hf.cellSizeX = hf.cellSizeY = cellSize;
    hf.sourcePath = path;
    hf.sourceDataType = r16 ? "UInt16" : "Float32";
    double scale = 1.0, offset = 0.0;
    if (verticalRange && r16) {
        scale = (verticalRange->second - verticalRange->first) / kMaxR16;
        offset = verticalRange->first;
    }
    ConvertAndMaskHeights(hf, scale, offset, absurdHeight);
    return hf;
}

void WriteRawHeightfield(const Heightfield& hf, const std::string& path,
                         std::optional<HeightRange> range) {
    const bool r16 = IsR16(path);
    CheckHeightfieldShape(hf, path);
    RefuseToOverwriteInput(path, hf.sourcePath);

    std::string bytes;  // little-endian samples
    if (r16) {
        const std::vector<uint16_t> values =
            QuantiseHeights(hf, ResolveQuantisationRange(hf, range, kMaxR16, path), kMaxR16);
        bytes.reserve(values.size() * 2);
        for (uint16_t v : values) {
            bytes.push_back(static_cast<char>(v & 0xff));
            bytes.push_back(static_cast<char>(v >> 8));
        }
    } else {
        bytes.reserve(hf.CellCount() * 4);
        for (size_t i = 0; i < hf.CellCount(); ++i) {
            const float value = hf.valid[i] ? hf.z[i] : std::numeric_limits<float>::quiet_NaN();
            uint32_t bits;
            std::memcpy(&bits, &value, sizeof bits);
            for (int shift = 0; shift < 32; shift += 8) {
                bytes.push_back(static_cast<char>(bits >> shift));
            }
        }
    }

    WriteFileAtomically(path, bytes);
}

HeightRange ValidHeightRange(const Heightfield& hf, const std::string& where) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (size_t i = 0; i < hf.z.size(); ++i) {
        if (!hf.valid[i]) continue;
        lo = std::min(lo, double(hf.z[i]));
        hi = std::max(hi, double(hf.z[i]));
    }
    if (lo > hi) throw Error(where, "the heightfield has no valid cells");
    return {lo, hi};
}

HeightRange ResolveQuantisationRange(const Heightfield& hf, std::optional<HeightRange> range,
                                     unsigned maxValue, const std::string& where) {
    if (range) {
        CheckHeightRange(*range, "range", where);
        return *range;
    }
    auto [lo, hi] = ValidHeightRange(hf, where);
    if (hi == lo) hi = lo + 1.0;
    if (std::find(hf.valid.begin(), hf.valid.end(), uint8_t{0}) != hf.valid.end()) {
        lo -= (hi - lo) / (maxValue - 1);
    }
    return {lo, hi};
}

std::vector<uint16_t> QuantiseHeights(const Heightfield& hf, HeightRange range, unsigned maxValue,
                                      size_t* clamped) {
    const bool anyInvalid =
        std::find(hf.valid.begin(), hf.valid.end(), uint8_t{0}) != hf.valid.end();
    const double lowest = anyInvalid ? 1.0 : 0.0;
    const double scale = maxValue / (range.second - range.first);
    std::vector<uint16_t> values(hf.CellCount(), 0);
    size_t outside = 0;
    for (size_t i = 0; i < values.size(); ++i) {
        if (!hf.valid[i]) continue;
        double q = std::round((double(hf.z[i]) - range.first) * scale);
        if (!(q >= lowest && q <= maxValue)) {
            ++outside;
            q = std::clamp(std::isnan(q) ? lowest : q, lowest, double(maxValue));
        }
        values[i] = static_cast<uint16_t>(q);
    }
    if (clamped) *clamped = outside;
    return values;
}

}  // namespace strata
