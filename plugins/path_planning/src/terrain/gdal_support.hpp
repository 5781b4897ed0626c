#pragma once
// What every GDAL reader of the plugin needs (the DEM loader, the no-fly-zones term): GDAL's
// drivers registered once, its error messages kept quiet while we read and quoted in our own
// errors instead, and a dataset that closes itself.

#include <gdal_priv.h>

#include <memory>
#include <mutex>
#include <string>

namespace starling::path_planning::detail {

inline void ensure_gdal_registered() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

// GDAL reports problems through a global handler that prints to stderr.
class QuietGdalErrors {
  public:
    QuietGdalErrors() {
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
    }
    ~QuietGdalErrors() { CPLPopErrorHandler(); }
    QuietGdalErrors(const QuietGdalErrors&) = delete;
    QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
    static std::string last_message() {
        const char* message = CPLGetLastErrorMsg();
        return message && *message ? message : "no message from GDAL";
    }
};

struct DatasetCloser {
    void operator()(GDALDataset* dataset) const { GDALClose(GDALDataset::ToHandle(dataset)); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

}  // namespace starling::path_planning::detail
