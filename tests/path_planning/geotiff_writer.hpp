#pragma once
// Small GeoTIFFs made by the tests with GDAL: any size, CRS, geotransform and height function.

#include <catch2/catch.hpp>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starling::testing {

struct RasterSpec {
    int columns = 20;
    int rows = 10;
    int bands = 1;
    std::string epsg_crs;  // empty: no CRS
    std::array<double, 6> geotransform{};
    std::optional<double> nodata;
    std::vector<std::string> band_names;  // descriptions of bands 1, 2, ... (fewer: unnamed)
    double band_step = 0.0;               // band b holds height(c, r) + band_step * (b - 1)
};

// 20 x 10 pixels of 30 m in WGS 84 / UTM zone 33N (metres), north up.
inline RasterSpec projected_spec() {
    RasterSpec s;
    s.epsg_crs = "EPSG:32633";
    s.geotransform = {500000.0, 30.0, 0.0, 4600000.0, 0.0, -30.0};
    return s;
}

// A plane in pixels: bilinear interpolation reproduces it exactly.
inline double plane(int c, int r) {
    return 100.0 + 2.0 * c - 3.0 * r;
}

// Writes a Float32 GeoTIFF whose pixel (c, r) holds height(c, r).
template <class Height>
std::filesystem::path write_geotiff(const std::filesystem::path& file, const RasterSpec& spec,
                                    Height height) {
    GDALAllRegister();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    REQUIRE(driver != nullptr);
    GDALDataset* d = driver->Create(file.string().c_str(), spec.columns, spec.rows, spec.bands,
                                    GDT_Float32, nullptr);
    REQUIRE(d != nullptr);
    auto gt = spec.geotransform;
    d->SetGeoTransform(gt.data());
    if (!spec.epsg_crs.empty()) {
        OGRSpatialReference srs;
        REQUIRE(srs.SetFromUserInput(spec.epsg_crs.c_str()) == OGRERR_NONE);
        d->SetSpatialRef(&srs);
    }
    std::vector<float> values(std::size_t(spec.columns * spec.rows));
    for (int r = 0; r < spec.rows; ++r)
        for (int c = 0; c < spec.columns; ++c)
            values[std::size_t(r * spec.columns + c)] = float(height(c, r));
    for (int b = 1; b <= spec.bands; ++b) {
        GDALRasterBand* band = d->GetRasterBand(b);
        if (spec.nodata) band->SetNoDataValue(*spec.nodata);
        if (std::size_t(b) <= spec.band_names.size())
            band->SetDescription(spec.band_names[std::size_t(b - 1)].c_str());
        std::vector<float> shifted = values;
        for (float& v : shifted)
            v += float(spec.band_step * (b - 1));
        REQUIRE(band->RasterIO(GF_Write, 0, 0, spec.columns, spec.rows, shifted.data(),
                               spec.columns, spec.rows, GDT_Float32, 0, 0, nullptr) == CE_None);
    }
    GDALClose(d);
    return file;
}

}  // namespace starling::testing
