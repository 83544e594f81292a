// Heightfield import/export through GDAL: masking, windows, metric cell sizes, atomic writes.
#include "src/terrain/gdal_heightfield.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <sstream>
#include <tuple>
#include <utility>

#include "src/common/atomic_file.h"
#include "src/common/error.h"
#include "src/common/format_number.h"
#include "src/terrain/raw_heightfield.h"

namespace strata {

namespace fs = std::filesystem;

namespace {

/// Significant digits of the numbers in error messages: enough to tell two nearby values apart.
constexpr int kMessageDigits = 10;

struct DatasetCloser {
    void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

void RegisterGdal() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

/// Routes GDAL errors on this thread away from stderr while alive, keeping the first failure.
class GdalErrorCapture {
  public:
    GdalErrorCapture() {
        CPLPushErrorHandlerEx(&Handler, this);
        CPLErrorReset();
    }
    ~GdalErrorCapture() { CPLPopErrorHandler(); }
    GdalErrorCapture(const GdalErrorCapture&) = delete;
    GdalErrorCapture& operator=(const GdalErrorCapture&) = delete;

    bool Failed() const { return !failure_.empty(); }
    /// The first failure message, else GDAL's last error message.
    std::string Message() const {
        if (!failure_.empty()) return failure_;
        const std::string last = CPLGetLastErrorMsg();
        return last.empty() ? "GDAL gave no reason" : last;
    }

  private:
    static void CPL_STDCALL Handler(CPLErr level, CPLErrorNum, const char* message) {
        auto* self = static_cast<GdalErrorCapture*>(CPLGetErrorHandlerUserData());
        if (level >= CE_Failure && self->failure_.empty()) self->failure_ = message;
    }
    std::string failure_;
};

std::string LowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    if (!ext.empty()) ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

/// True when the space-separated `list` holds `word` (case-insensitive).
bool ListHas(const char* list, const std::string& word) {
    if (list == nullptr) return false;
    std::istringstream words(list);
    for (std::string item; words >> item;) {
        if (EQUAL(item.c_str(), word.c_str())) return true;
    }
    return false;
}

/// The GDALTranslate arguments of the read's window, "-srcwin ..." or "-projwin ...", or none
/// for the whole raster; throws where the window cannot apply to `ds`.
std::vector<std::string> WindowArguments(const HeightfieldReadOptions& options, GDALDataset& ds,
                                         const std::string& path) {
    if (options.srcWin && options.projWin) throw Error(path, "give srcWin or projWin, not both");
    std::vector<std::string> args;
    if (options.srcWin) {
        args.push_back("-srcwin");
        for (int v : *options.srcWin) args.push_back(std::to_string(v));
    } else if (options.projWin) {
        std::array<double, 6> gt{};
        if (ds.GetGeoTransform(gt.data()) != CE_None)
            throw Error(path, "projWin needs a geotransform; this raster has none");
        if (gt[2] != 0.0 || gt[4] != 0.0) {
            throw Error(path, "projWin needs a north-up geotransform (no rotation); use srcWin");
        }
        // GDALTranslate sizes its MEM copy from the window in pixels before -epo compares it
        // with the raster: a degenerate geotransform made a fuzzed window of 129 GB. A window
        // must span no more pixels than the raster has (one of rounding aside).
        const auto& w = *options.projWin;  // ulx, uly, lrx, lry
        const double columns = std::fabs((w[2] - w[0]) / gt[1]);
        const double rows = std::fabs((w[3] - w[1]) / gt[5]);
        if (!(columns <= ds.GetRasterXSize() + 1.0) || !(rows <= ds.GetRasterYSize() + 1.0)) {
            throw Error(path, "projWin spans " + FormatNumber(columns, 6) + " x " +
                                  FormatNumber(rows, 6) + " pixels of a " +
                                  std::to_string(ds.GetRasterXSize()) + " x " +
                                  std::to_string(ds.GetRasterYSize()) +
                                  " raster: it must lie inside the raster");
        }
        args.push_back("-projwin");
        for (double v : *options.projWin) args.push_back(FormatNumber(v, 17));
    }
    return args;
}

/// Band `band` of `src` inside the window `windowArgs` (see WindowArguments) as a one-band MEM
/// dataset, cut by GDALTranslate exactly as gdal_translate cuts it (projWin rounded to whole
/// pixels, the geotransform shifted). A window not wholly inside the raster is an error
/// (-epo, -eco); `field` ("srcWin" or "projWin") prefixes GDAL's message.
DatasetPtr TranslateWindow(GDALDataset& src, int band, std::vector<std::string> windowArgs,
                           const std::string& field, const std::string& path) {
    std::vector<std::string> args = {"-of", "MEM", "-b", std::to_string(band), "-epo"};
    args.insert(args.end(), windowArgs.begin(), windowArgs.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    GdalErrorCapture errors;
    std::unique_ptr<GDALTranslateOptions, void (*)(GDALTranslateOptions*)> options(
        GDALTranslateOptionsNew(argv.data(), nullptr), GDALTranslateOptionsFree);
    if (!options) throw Error(path, field + ": " + errors.Message());
    DatasetPtr window(GDALDataset::FromHandle(
        GDALTranslate("", GDALDataset::ToHandle(&src), options.get(), nullptr)));
    if (!window) throw Error(path, field + ": " + errors.Message());
    return window;
}

/// Sets hf.cellSizeX/Y in metres from the geotransform (converting degrees at the centre
/// latitude for a geographic CRS), or from the cellSize option.
void SetCellSize(Heightfield& hf, const OGRSpatialReference* srs,
                 const HeightfieldReadOptions& options, const std::string& path) {
    const auto& gt = hf.geo.geotransform;
    if (options.cellSize || !hf.geo.hasGeotransform) {
        hf.cellSizeX = hf.cellSizeY = options.cellSize.value_or(1.0);
        CheckCellSize(hf.cellSizeX, "cellSize", path);
        return;
    }
    double metresX = 1.0, metresY = 1.0;  // metres per CRS unit along x and y
    if (srs != nullptr && hf.geo.geographic) {
        const double degreesPerUnit = srs->GetAngularUnits() * 180.0 / std::numbers::pi;
        const double latitude =
            (gt[3] + 0.5 * hf.width * gt[4] + 0.5 * hf.height * gt[5]) * degreesPerUnit;
        if (!(std::abs(latitude) <= 90.0)) {
            throw Error(path, "geotransform puts the centre latitude at " +
                                  FormatNumber(latitude, kMessageDigits) +
                                  " degrees, outside +-90");
        }
        const double phi = latitude * std::numbers::pi / 180.0;
        double perDegreeLat, perDegreeLon;
        if (options.metresPerDegree) {
            perDegreeLat = *options.metresPerDegree;
            if (!(perDegreeLat > 0.0 && std::isfinite(perDegreeLat))) {
                throw Error(path, "metresPerDegree " + FormatNumber(perDegreeLat, kMessageDigits) +
                                      " must be > 0");
            }
            perDegreeLon = perDegreeLat * std::cos(phi);
        } else {
            const double a = srs->GetSemiMajor();
            const double inverseFlattening = srs->GetInvFlattening();
            const double f = inverseFlattening > 0.0 ? 1.0 / inverseFlattening : 0.0;
            const double e2 = f * (2.0 - f);
            const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
            const double radiansPerDegree = std::numbers::pi / 180.0;
            perDegreeLat = a * (1.0 - e2) / std::pow(w, 1.5) * radiansPerDegree;
            perDegreeLon = a / std::sqrt(w) * std::cos(phi) * radiansPerDegree;
        }
        metresX = perDegreeLon * degreesPerUnit;
        metresY = perDegreeLat * degreesPerUnit;
    } else if (srs != nullptr) {
        metresX = metresY = srs->GetLinearUnits();
    }
    hf.cellSizeX = std::hypot(gt[1] * metresX, gt[4] * metresY);
    hf.cellSizeY = std::hypot(gt[2] * metresX, gt[5] * metresY);
    CheckCellSize(hf.cellSizeX, "geotransform cell size x", path);
    CheckCellSize(hf.cellSizeY, "geotransform cell size y", path);
}

/// GDAL's progress callback over a WriteProgressFn (`arg`): GDAL cancels when it returns FALSE.
int CPL_STDCALL ReportWriteProgress(double fraction, const char*, void* arg) {
    return (*static_cast<const WriteProgressFn*>(arg))(fraction) ? TRUE : FALSE;
}

/// Writes one band of `type` samples with hf's size and georeferencing through `driver`,
/// atomically, after refusing to overwrite hf.sourcePath; GDAL's progress goes to `progress`.
void WriteBand(const Heightfield& hf, GDALDriver* driver, GDALDataType type, void* data,
               std::optional<double> nodata, const CPLStringList& creationOptions,
               const WriteProgressFn& progress, const std::string& path) {
    RefuseToOverwriteInput(path, hf.sourcePath);
    GdalErrorCapture errors;
    GDALDriver* memDriver = GetGDALDriverManager()->GetDriverByName("MEM");
    DatasetPtr mem(memDriver->Create("", hf.width, hf.height, 1, type, nullptr));
    if (!mem) throw Error(path, "cannot create an in-memory raster: " + errors.Message());
    if (hf.geo.hasGeotransform) {
        std::array<double, 6> gt = hf.geo.geotransform;
        mem->SetGeoTransform(gt.data());
    }
    if (!hf.geo.crsWkt.empty() && mem->SetProjection(hf.geo.crsWkt.c_str()) != CE_None) {
        throw Error(path, "the heightfield's CRS WKT is not usable: " + errors.Message());
    }
    GDALRasterBand* band = mem->GetRasterBand(1);
    if (nodata) band->SetNoDataValue(*nodata);
    if (band->RasterIO(GF_Write, 0, 0, hf.width, hf.height, data, hf.width, hf.height, type, 0, 0,
                       nullptr) != CE_None) {
        throw Error(path, "cannot fill the in-memory raster: " + errors.Message());
    }

    AtomicOutput output(path);
    WriteProgressFn report = progress;  // GDAL's progress argument is a void*
    DatasetPtr written(driver->CreateCopy(output.TempPath().c_str(), mem.get(), FALSE,
                                          creationOptions.List(),
                                          report ? ReportWriteProgress : nullptr, &report));
    if (!written) {
        throw Error(path, std::string("cannot write as ") + driver->GetDescription() + ": " +
                              errors.Message());
    }
    written.reset();  // closes and flushes
    if (errors.Failed()) {
        throw Error(path, std::string("writing as ") + driver->GetDescription() +
                              " failed: " + errors.Message());
    }
    std::error_code ec;
    const bool newAuxXml = fs::exists(output.TempPath() + ".aux.xml", ec);
    output.Commit();
    if (!newAuxXml) fs::remove(path + ".aux.xml", ec);  // a stale sidecar would override
}

/// The driver for `format`, else the first writable raster driver claiming the extension,
/// else GTiff.
GDALDriver* ChooseDriver(const std::string& path, const std::string& format) {
    GDALDriverManager* drivers = GetGDALDriverManager();
    GDALDriver* driver = nullptr;
    if (!format.empty()) {
        driver = drivers->GetDriverByName(format.c_str());
        if (driver == nullptr) throw Error(path, "format '" + format + "' is no GDAL driver");
    } else {
        const std::string ext = LowerExtension(path);
        for (int i = 0; i < drivers->GetDriverCount() && driver == nullptr && !ext.empty(); ++i) {
            GDALDriver* candidate = drivers->GetDriver(i);
            if (candidate->GetMetadataItem(GDAL_DCAP_RASTER) &&
                (candidate->GetMetadataItem(GDAL_DCAP_CREATE) ||
                 candidate->GetMetadataItem(GDAL_DCAP_CREATECOPY)) &&
                (ListHas(candidate->GetMetadataItem(GDAL_DMD_EXTENSIONS), ext) ||
                 ListHas(candidate->GetMetadataItem(GDAL_DMD_EXTENSION), ext))) {
                driver = candidate;
            }
        }
        if (driver == nullptr) driver = drivers->GetDriverByName("GTiff");
    }
    if (!driver->GetMetadataItem(GDAL_DCAP_RASTER) ||
        (!driver->GetMetadataItem(GDAL_DCAP_CREATE) &&
         !driver->GetMetadataItem(GDAL_DCAP_CREATECOPY))) {
        throw Error(path,
                    std::string("format '") + driver->GetDescription() + "' cannot write rasters");
    }
    return driver;
}

/// GTiff defaults (DEFLATE, float predictor, tiles) overridden by the NAME=VALUE options.
CPLStringList CreationOptions(GDALDriver* driver, const std::vector<std::string>& options,
                              const std::string& path) {
    CPLStringList list;
    if (EQUAL(driver->GetDescription(), "GTiff")) {
        list.SetNameValue("COMPRESS", "DEFLATE");
        list.SetNameValue("PREDICTOR", "3");
        list.SetNameValue("TILED", "YES");
    }
    for (const std::string& option : options) {
        const size_t equals = option.find('=');
        if (equals == std::string::npos || equals == 0) {
            throw Error(path, "creation option '" + option + "' is not NAME=VALUE");
        }
        list.SetNameValue(option.substr(0, equals).c_str(), option.substr(equals + 1).c_str());
    }
    return list;
}

}  // namespace

namespace {
/// GDAL reads a raster block by block and allocates a whole block first, sized by the file's
/// header; with INTERLEAVE=PIXEL a block holds every band's samples. A 430-byte fuzzed TIFF
/// declared 65,529 pixel-interleaved bands in strips of 32,772 x 1 cells, and reading band 1
/// allocated 4 GiB. Such a block cannot come from the file's own bytes: a block over 256 MiB
/// that is also over 64x the whole file (DEMs deflate by 2-4x) is refused as malformed before
/// anything is read.
void CheckBlockSize(GDALDataset& ds, GDALRasterBand& band, const std::string& what,
                    const std::string& path) {
    int bx = 0, by = 0;
    band.GetBlockSize(&bx, &by);
    const char* interleave = ds.GetMetadataItem("INTERLEAVE", "IMAGE_STRUCTURE");
    const bool pixel = interleave != nullptr && EQUAL(interleave, "PIXEL");
    const double bytes = double(bx) * double(by) *
                         GDALGetDataTypeSizeBytes(band.GetRasterDataType()) *
                         (pixel ? ds.GetRasterCount() : 1);
    VSIStatBufL stat{};
    const double fileBytes = VSIStatExL(path.c_str(), &stat, VSI_STAT_SIZE_FLAG) == 0
                                 ? double(stat.st_size)
                                 : std::numeric_limits<double>::infinity();
    if (bx > 0 && by > 0 && (bytes <= 256.0 * 1048576.0 || bytes <= 64.0 * fileBytes)) return;
    throw Error(path, what + " is read in blocks of " + std::to_string(bx) + " x " +
                          std::to_string(by) + " cells" +
                          (pixel ? " x " + std::to_string(ds.GetRasterCount()) + " bands" : "") +
                          " (" + FormatNumber(bytes / 1048576.0, 4) + " MiB each) from a file of " +
                          FormatNumber(fileBytes, 4) + " bytes: a malformed file");
}

/// The band a read takes its heights from, with its sample type.
struct SourceBand {
    GDALRasterBand* band = nullptr;
    GDALDataType type = GDT_Unknown;
    std::string typeName;
};

/// options.band of `ds`, refused when the raster is empty, the band does not exist, its
/// blocks could not come from the file or its samples are complex numbers.
SourceBand OpenBand(GDALDataset& ds, const HeightfieldReadOptions& options,
                    const std::string& path) {
    const int rasterWidth = ds.GetRasterXSize(), rasterHeight = ds.GetRasterYSize();
    if (rasterWidth <= 0 || rasterHeight <= 0) {
        throw Error(path, "raster size " + std::to_string(rasterWidth) + " x " +
                              std::to_string(rasterHeight) + " is empty");
    }
    if (options.band < 1 || options.band > ds.GetRasterCount()) {
        throw Error(path, "band " + std::to_string(options.band) +
                              " does not exist (the raster has " +
                              std::to_string(ds.GetRasterCount()) + " band(s))");
    }
    SourceBand source;
    source.band = ds.GetRasterBand(options.band);
    const std::string bandName = "band " + std::to_string(options.band);
    CheckBlockSize(ds, *source.band, bandName, path);
    source.type = source.band->GetRasterDataType();
    source.typeName = GDALGetDataTypeName(source.type);
    if (GDALDataTypeIsComplex(source.type)) {
        throw Error(path, "band " + std::to_string(options.band) + " holds complex numbers (" +
                              source.typeName + "), not heights");
    }
    return source;
}

/// Vertical scaling (scale, offset): verticalRange for 8/16-bit samples (required for PNG),
/// else the band's own scale/offset.
std::pair<double, double> VerticalScale(GDALDataset& ds, const SourceBand& source,
                                        const HeightfieldReadOptions& options,
                                        const std::string& path) {
    const GDALDataType type = source.type;
    double scale = source.band->GetScale(), offset = source.band->GetOffset();
    if (options.verticalRange) {
        if (type != GDT_Byte && type != GDT_UInt16) {
            throw Error(path, "verticalRange applies to 8/16-bit unsigned rasters; band " +
                                  std::to_string(options.band) + " is " + source.typeName);
        }
        CheckHeightRange(*options.verticalRange, "verticalRange", path);
        const double maxValue = type == GDT_Byte ? 255.0 : 65535.0;
        scale = (options.verticalRange->second - options.verticalRange->first) / maxValue;
        offset = options.verticalRange->first;
    } else if (EQUAL(ds.GetDriverName(), "PNG")) {
        throw Error(path,
                    "verticalRange (min, max height in metres) is required: a PNG has no vertical "
                    "units");
    }
    return {scale, offset};
}

/// hf's georeferencing (geotransform, CRS), size and metric cell size, from `ds`.
void Georeference(Heightfield& hf, GDALDataset& ds, const HeightfieldReadOptions& options,
                  const std::string& path) {
    hf.geo.hasGeotransform = ds.GetGeoTransform(hf.geo.geotransform.data()) == CE_None;
    if (!hf.geo.hasGeotransform) hf.geo.geotransform = GeoReference{}.geotransform;
    const OGRSpatialReference* srs = ds.GetSpatialRef();
    if (srs != nullptr) {
        char* wkt = nullptr;
        const char* wktOptions[] = {"FORMAT=WKT2_2019", nullptr};
        if (srs->exportToWkt(&wkt, wktOptions) == OGRERR_NONE) hf.geo.crsWkt = wkt;
        CPLFree(wkt);
        hf.geo.geographic = srs->IsGeographic();
    }

    hf.width = ds.GetRasterXSize();
    hf.height = ds.GetRasterYSize();
    SetCellSize(hf, srs, options, path);
}

/// The band's samples as float32 into hf.z (hf sized already), its nodata mask into hf.valid
/// and its nodata value into hf.nodata. bandNumber names the band in errors.
void ReadSamples(Heightfield& hf, GDALRasterBand& band, int bandNumber,
                 const GdalErrorCapture& errors, const std::string& path) {
    hf.z.resize(hf.CellCount());
    if (band.RasterIO(GF_Read, 0, 0, hf.width, hf.height, hf.z.data(), hf.width, hf.height,
                      GDT_Float32, 0, 0, nullptr) != CE_None) {
        throw Error(path,
                    "cannot read band " + std::to_string(bandNumber) + ": " + errors.Message());
    }
    hf.valid.assign(hf.CellCount(), 1);
    if (!(band.GetMaskFlags() & GMF_ALL_VALID)) {
        if (band.GetMaskBand()->RasterIO(GF_Read, 0, 0, hf.width, hf.height, hf.valid.data(),
                                         hf.width, hf.height, GDT_Byte, 0, 0, nullptr) != CE_None) {
            throw Error(path, "cannot read the nodata mask of band " + std::to_string(bandNumber) +
                                  ": " + errors.Message());
        }
        for (uint8_t& v : hf.valid) {
            v = v != 0;
            hf.masked.nodata += v == 0;
        }
    }
    int hasNodata = 0;
    const double nodata = band.GetNoDataValue(&hasNodata);
    if (hasNodata) hf.nodata = nodata;
}
}  // namespace

Heightfield ReadHeightfield(const std::string& path, const HeightfieldReadOptions& options) {
    if (IsRawHeightfieldPath(path)) {
        if (options.srcWin || options.projWin) {
            throw Error(path, "srcWin/projWin are not supported for raw heightfields");
        }
        return ReadRawHeightfield(path, options.rawWidth, options.rawHeight, options.rawCellSize,
                                  options.verticalRange, options.absurdHeight);
    }
    std::error_code ec;
    if (path.rfind("/vsi", 0) != 0 && !fs::exists(path, ec)) throw Error(path, "file not found");

    RegisterGdal();
    GdalErrorCapture errors;
    DatasetPtr ds(
        GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
    if (!ds) throw Error(path, "cannot read as a raster: " + errors.Message());
    SourceBand source = OpenBand(*ds, options, path);
    const auto [scale, offset] = VerticalScale(*ds, source, options, path);

    // A window is cut out by GDALTranslate as a one-band MEM dataset, which is then read whole.
    const std::vector<std::string> windowArgs = WindowArguments(options, *ds, path);
    if (!windowArgs.empty()) {
        ds = TranslateWindow(*ds, options.band, windowArgs, options.srcWin ? "srcWin" : "projWin",
                             path);
        source.band = ds->GetRasterBand(1);
    }

    Heightfield hf;
    hf.sourcePath = path;
    hf.sourceDataType = source.typeName;
    Georeference(hf, *ds, options, path);
    ReadSamples(hf, *source.band, options.band, errors, path);
    ConvertAndMaskHeights(hf, scale, offset, options.absurdHeight);
    return hf;
}

HeightfieldWriteReport WriteHeightfield(const Heightfield& hf, const std::string& path,
                                        const HeightfieldWriteOptions& options) {
    CheckHeightfieldShape(hf, path);
    HeightfieldWriteReport report;
    report.path = path;
    if (options.format.empty() && IsRawHeightfieldPath(path)) {
        report.quantised = IsR16(path);
        report.format = report.quantised ? "r16" : "r32";
        if (report.quantised) {
            const HeightRange range = ResolveQuantisationRange(hf, options.range, 65535, path);
            std::tie(report.rangeMin, report.rangeMax) = range;
            QuantiseHeights(hf, range, 65535, &report.clampedCells);
            WriteRawHeightfield(hf, path, range);
        } else {
            std::tie(report.rangeMin, report.rangeMax) = ValidHeightRange(hf, path);
            WriteRawHeightfield(hf, path);
        }
        return report;
    }

    RegisterGdal();
    GDALDriver* driver = ChooseDriver(path, options.format);
    report.format = driver->GetDescription();
    const CPLStringList creationOptions = CreationOptions(driver, options.creationOptions, path);
    const char* types = driver->GetMetadataItem(GDAL_DMD_CREATIONDATATYPES);
    const bool floats = types == nullptr || ListHas(types, "Float32");
    if (floats) {
        std::tie(report.rangeMin, report.rangeMax) = ValidHeightRange(hf, path);
        report.nodata = hf.nodata;
        std::vector<float> data = hf.z;
        WriteBand(hf, driver, GDT_Float32, data.data(), report.nodata, creationOptions,
                  options.progress, path);
        return report;
    }
    const bool sixteen = ListHas(types, "UInt16");
    if (!sixteen && !ListHas(types, "Byte")) {
        throw Error(path, "format " + report.format + " writes none of Float32, UInt16, Byte");
    }
    const unsigned maxValue = sixteen ? 65535 : 255;
    const HeightRange range = ResolveQuantisationRange(hf, options.range, maxValue, path);
    report.quantised = true;
    std::tie(report.rangeMin, report.rangeMax) = range;
    std::vector<uint16_t> values = QuantiseHeights(hf, range, maxValue, &report.clampedCells);
    if (std::find(hf.valid.begin(), hf.valid.end(), uint8_t{0}) != hf.valid.end()) {
        report.nodata = 0.0;
    }
    if (sixteen) {
        WriteBand(hf, driver, GDT_UInt16, values.data(), report.nodata, creationOptions,
                  options.progress, path);
    } else {
        std::vector<uint8_t> bytes(values.begin(), values.end());
        WriteBand(hf, driver, GDT_Byte, bytes.data(), report.nodata, creationOptions,
                  options.progress, path);
    }
    return report;
}

void CheckHeightfieldOutput(const std::string& path, const HeightfieldWriteOptions& options) {
    if (options.format.empty() && IsRawHeightfieldPath(path)) return;
    RegisterGdal();
    GDALDriver* driver = ChooseDriver(path, options.format);
    const CPLStringList list = CreationOptions(driver, options.creationOptions, path);
    if (!GDALValidateCreationOptions(driver, list.List()))
        throw Error(path, std::string("creation options not valid for ") +
                              driver->GetDescription() + ": " + CPLGetLastErrorMsg());
}

void WriteFloatMask(const Heightfield& like, const std::vector<float>& values,
                    const std::string& path, float nodata, const WriteProgressFn& progress) {
    CheckHeightfieldShape(like, path);
    if (values.size() != like.CellCount()) {
        throw Error(path, "mask has " + std::to_string(values.size()) + " values for " +
                              std::to_string(like.width) + " x " + std::to_string(like.height) +
                              " cells");
    }
    RegisterGdal();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    std::vector<float> data(values);
    for (size_t i = 0; i < data.size(); ++i) {
        if (!like.valid[i]) data[i] = nodata;
    }
    WriteBand(like, gtiff, GDT_Float32, data.data(), double(nodata),
              CreationOptions(gtiff, {}, path), progress, path);
}

}  // namespace strata
