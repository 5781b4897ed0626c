#pragma once
// The `no-fly-zones` cost term: polygons the path must not enter (airspace restrictions,
// private land, a crowd), read from any vector file GDAL reads (GeoJSON, KML, Shapefile,
// GeoPackage), placed on the terrain through its georeference. A hard term: a segment whose plane
// projection enters a polygon, or comes closer to its boundary than `margin`, makes the path
// infeasible. Its value is 0 on a path that keeps out; the violation is, per segment and
// polygon, the length inside plus the margin, or the margin's shortfall (metres), so
// that the constraint rules steer a path out of a zone. Safe mode only, like every added term.

#include "starling/path_planning/cost/path_cost_term.hpp"

#include <array>
#include <vector>

namespace starling::path_planning {

class NoFlyZonesTerm final : public CopyablePathCostTerm<NoFlyZonesTerm> {
  public:
    // Each polygon is its rings (the outer one and any holes), each ring its points in the
    // mode's plane; margin in the same units.
    using Ring = std::vector<std::array<double, 2>>;
    using Polygon = std::vector<Ring>;
    NoFlyZonesTerm(std::vector<Polygon> polygons, double margin);

    bool hard() const override { return true; }
    bool reads_altitudes() const override { return false; }  // zones are walls from the ground up
    TermValue evaluate(const PathGeometry& path, bool stop_early, double& violation) const override;

    // How far a segment a-b intrudes into polygon p: the length inside it plus the margin, or
    // margin - (its distance to the boundary) when it stays outside but closer than the margin;
    // 0 when it keeps out.
    double intrusion(std::size_t p, std::array<double, 2> a, std::array<double, 2> b) const;

  private:
    struct Zone {
        Polygon rings;
        SegmentBox box;  // widened by the margin
    };
    std::vector<Zone> zones_;
    double margin_;
    mutable std::vector<double> crossings_;  // scratch: where a segment crosses a ring
};

// The term's registry entry (register_cost_terms adds it).
CostTermEntry no_fly_zones_entry();

}  // namespace starling::path_planning
