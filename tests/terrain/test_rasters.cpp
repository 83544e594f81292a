// Test helpers: GDAL-made input rasters.
#include "test_rasters.h"

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

namespace strata::test {

void MakeRaster(const std::string& path, const std::string& driver, const RasterSpec& spec) {
    GDALAllRegister();
    // Warnings about deliberately odd inputs stay off the test log; failures still fail below.
    struct QuietGdal {
        QuietGdal() { CPLPushErrorHandler(CPLQuietErrorHandler); }
        ~QuietGdal() { CPLPopErrorHandler(); }
    } quiet;
    ASSERT_EQ(spec.values.size(), size_t(spec.width) * size_t(spec.height));
    GDALDataset* mem = GetGDALDriverManager()->GetDriverByName("MEM")->Create(
        "", spec.width, spec.height, spec.bands, spec.type, nullptr);
    ASSERT_NE(mem, nullptr);
    if (spec.geotransform) {
        std::array<double, 6> gt = *spec.geotransform;
        mem->SetGeoTransform(gt.data());
    }
    if (!spec.srs.empty()) {
        OGRSpatialReference srs;
        ASSERT_EQ(srs.SetFromUserInput(spec.srs.c_str()), OGRERR_NONE) << spec.srs;
        mem->SetSpatialRef(&srs);
    }
    for (int b = 1; b <= spec.bands; ++b) {
        std::vector<double> values = spec.values;
        for (double& v : values) v += b - 1;
        GDALRasterBand* band = mem->GetRasterBand(b);
        if (spec.nodata) band->SetNoDataValue(*spec.nodata);
        ASSERT_EQ(band->RasterIO(GF_Write, 0, 0, spec.width, spec.height, values.data(), spec.width,
                                 spec.height, GDT_Float64, 0, 0, nullptr),
                  CE_None);
    }
    std::vector<const char*> options;
    for (const std::string& o : spec.creationOptions) options.push_back(o.c_str());
    options.push_back(nullptr);
    GDALDriver* out = GetGDALDriverManager()->GetDriverByName(driver.c_str());
    ASSERT_NE(out, nullptr) << driver;
    GDALDataset* ds = out->CreateCopy(path.c_str(), mem, FALSE, const_cast<char**>(options.data()),
                                      nullptr, nullptr);
    GDALClose(mem);
    ASSERT_NE(ds, nullptr) << path << ": " << CPLGetLastErrorMsg();
    GDALClose(ds);
}

namespace {

GDALDataset* OpenOrFail(const std::string& path) {
    GDALAllRegister();
    auto* ds = GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY);
    EXPECT_NE(ds, nullptr) << path;
    return ds;
}

}  // namespace

std::vector<double> ReadBand(const std::string& path, int band) {
    GDALDataset* ds = OpenOrFail(path);
    if (ds == nullptr) return {};
    const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
    std::vector<double> values(size_t(w) * size_t(h));
    EXPECT_EQ(ds->GetRasterBand(band)->RasterIO(GF_Read, 0, 0, w, h, values.data(), w, h,
                                                GDT_Float64, 0, 0, nullptr),
              CE_None);
    GDALClose(ds);
    return values;
}

std::vector<float> ReadBandFloat32(const std::string& path) {
    GDALDataset* ds = OpenOrFail(path);
    if (ds == nullptr) return {};
    const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
    std::vector<float> values(size_t(w) * size_t(h));
    EXPECT_EQ(ds->GetRasterBand(1)->GetRasterDataType(), GDT_Float32) << path;
    EXPECT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, values.data(), w, h, GDT_Float32,
                                             0, 0, nullptr),
              CE_None);
    GDALClose(ds);
    return values;
}

std::array<double, 6> ReadGeotransform(const std::string& path) {
    std::array<double, 6> gt{};
    GDALDataset* ds = OpenOrFail(path);
    if (ds == nullptr) return gt;
    EXPECT_EQ(ds->GetGeoTransform(gt.data()), CE_None) << path;
    GDALClose(ds);
    return gt;
}

std::string TerrainPath(const std::string& name) {
    return std::string(STRATA_TERRAINS_DIR) + "/" + name;
}

}  // namespace strata::test
