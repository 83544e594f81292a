// Fuzz entry: a raster file read from memory (/vsimem/) by ReadHeightfield. Header: flags, the
// extension, then what the flags ask for (band, srcWin, projWin, vertical range, cell size,
// metres per degree, absurd height); the rest is the file. Only the drivers strata documents
// (GTiff, AAIGrid, PNG; MEM for windows) are registered: GDAL's own drivers are fuzzed by
// OSS-Fuzz, this target fuzzes what strata does with what they return.
#include <cpl_conv.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <array>
#include <mutex>
#include <set>
#include <string>

#include "src/common/error.h"
#include "src/terrain/gdal_heightfield.h"
#include "tests/fuzz/fuzz_entries.h"
#include "tests/fuzz/fuzz_input.h"

namespace strata::fuzz {

namespace {

enum Flags : uint8_t {
    kBand = 1,
    kSrcWin = 2,
    kProjWin = 4,
    kRange = 8,
    kCellSize = 16,
    kMetresPerDegree = 32,
    kAbsurd = 64,
};

/// Cells a fuzzed raster may declare: a tiny file claiming a huge raster is a memory limit
/// question (issue 18's --max-memory), not a parser bug.
constexpr double kMaxCells = 1 << 20;

/// Registers GDAL once with only the documented raster drivers, no sidecar files written.
void SetUpGdal() {
    static std::once_flag once;
    std::call_once(once, [] {
        CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
        CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
        CPLSetConfigOption("CPL_DEBUG", "OFF");
        CPLSetConfigOption("GDAL_CACHEMAX", "16");  // MB: the block cache would hold rss high
        GDALAllRegister();
        const std::set<std::string> keep = {"GTiff", "AAIGrid", "PNG", "MEM"};
        std::string skip;
        GDALDriverManager* drivers = GetGDALDriverManager();
        for (int i = 0; i < drivers->GetDriverCount(); ++i) {
            const std::string name = drivers->GetDriver(i)->GetDescription();
            if (!keep.count(name)) skip += (skip.empty() ? "" : ",") + name;
        }
        // Comma-separated (names have spaces); ReadHeightfield's GDALAllRegister skips them again.
        CPLSetConfigOption("GDAL_SKIP", skip.c_str());
        drivers->AutoSkipDrivers();
    });
}

/// Whether the raster at `path` declares few enough cells to be read whole.
bool SmallEnough(const std::string& path) {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
    CPLPopErrorHandler();
    if (ds == nullptr) return true;  // ReadHeightfield must refuse it on its own
    const double cells = double(GDALGetRasterXSize(ds)) * double(GDALGetRasterYSize(ds));
    GDALClose(ds);
    return cells <= kMaxCells;
}

}  // namespace

void FuzzGdal(std::string_view data) {
    SetUpGdal();
    FuzzInput input(data);
    const uint8_t flags = input.Byte();
    static const std::array<const char*, 4> extensions = {"tif", "asc", "png", "dat"};
    const std::string path =
        std::string("/vsimem/fuzz.") + extensions[input.Byte() % extensions.size()];
    HeightfieldReadOptions options;
    if (flags & kBand) options.band = input.Byte() % 4;
    if (flags & kSrcWin) {
        options.srcWin =
            std::array<int, 4>{input.Int16(), input.Int16(), input.Int16(), input.Int16()};
    }
    if (flags & kProjWin) {
        options.projWin =
            std::array<double, 4>{input.Double(), input.Double(), input.Double(), input.Double()};
    }
    if (flags & kRange) {
        const double lo = input.Double();
        options.verticalRange = std::pair<double, double>{lo, input.Double()};
    }
    if (flags & kCellSize) options.cellSize = input.Double();
    if (flags & kMetresPerDegree) options.metresPerDegree = input.Double();
    if (flags & kAbsurd) options.absurdHeight = input.Double();

    const std::string_view file = input.Rest();
    VSILFILE* f = VSIFileFromMemBuffer(
        path.c_str(), reinterpret_cast<GByte*>(const_cast<char*>(file.data())), file.size(), FALSE);
    if (f == nullptr) return;
    VSIFCloseL(f);
    try {
        if (SmallEnough(path)) ReadHeightfield(path, options);
    } catch (const Error&) {
        // a clear refusal
    }
    VSIUnlink(path.c_str());
}

}  // namespace strata::fuzz
