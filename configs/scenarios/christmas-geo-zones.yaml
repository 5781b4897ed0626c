# christmas-geo with a no-fly zone across the direct line, read from a GeoJSON file in WGS84
# (zones/christmas-restricted.geojson), kept 30 m away: the cost term `no-fly-zones`
# (docs/cost-model.md). As christmas-geo: start, goal and threat centres in WGS84
# latitude/longitude (decimal degrees), as read off a map or a GPS. The DEM is in GDA94 / MGA
# zone 48; starling converts through GDAL/PROJ. Export it for a ground station with e.g.
#   starling plan configs/scenarios/christmas-geo-zones.yaml --takeoff 30 --finish land \
#       --export mission.waypoints --export mission.plan --export mission.kml
# (docs/missions.md).
description: christmas-geo with a no-fly zone (GeoJSON) across the direct line
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: {latitude: -10.50354, longitude: 105.61515, height: 150}
goal: {latitude: -10.47453, longitude: 105.65164, height: 150}
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {latitude: -10.48634, longitude: 105.62334, radius: 300}
  - {latitude: -10.49535, longitude: 105.64163, radius: 350}
  # A mast or a no-fly volume with a ceiling: 80 m tall above the ground at its centre.
  - {latitude: -10.47818, longitude: 105.63703, radius: 250, height: 80}
cost:
  drone_size: 1
  danger_distance: 50
  ground_clearance: 10
  terms:
    - {name: no-fly-zones, file: zones/christmas-restricted.geojson, margin: 30}
