#include "starling/path_planning/terrain/georeference.hpp"

#include "starling/core/error.hpp"

#include <ogr_spatialref.h>

#include <fmt/format.h>

namespace starling::path_planning {

std::string local_transverse_mercator_wkt(const GeographicPoint& centre,
                                          const std::string& geographic_wkt) {
    OGRSpatialReference geographic;
    if (geographic_wkt.empty()) {
        geographic.SetWellKnownGeogCS("WGS84");
    } else if (geographic.importFromWkt(geographic_wkt.c_str()) != OGRERR_NONE) {
        throw Error("local projection: cannot read the geographic CRS");
    }
    OGRSpatialReference local;
    local.SetProjCS(fmt::format("local transverse Mercator at {:.8f}, {:.8f}", centre.latitude,
                                centre.longitude)
                        .c_str());
    local.CopyGeogCSFrom(&geographic);
    local.SetTM(centre.latitude, centre.longitude, 1.0, 0.0, 0.0);
    local.SetLinearUnits(SRS_UL_METER, 1.0);
    char* text = nullptr;
    const char* options[] = {"FORMAT=WKT2_2019", nullptr};
    if (local.exportToWkt(&text, options) != OGRERR_NONE || !text) {
        CPLFree(text);
        throw Error("local projection: cannot write its WKT");
    }
    std::string wkt(text);
    CPLFree(text);
    return wkt;
}

}  // namespace starling::path_planning
