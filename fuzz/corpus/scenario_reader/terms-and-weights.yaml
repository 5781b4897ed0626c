# Cost terms and weights by name (docs/cost-model.md): a paper term's parameters set, a term
# added, weights by name.
mode: safe
terrain: {type: flat, height: 0, width: 2000, depth: 2000, resolution: 10, origin: {latitude: -33.87643, longitude: 151.191778}}
start: [100, 1000, 150]
goal: [1900, 1000, 150]
nodes: 5
altitude: {min: 100, max: 200}
threats: [{x: 1000, y: 1300, radius: 100}]
cost:
  weights: {length: 4, threats: 1, altitude: 10, smoothness: 2, no-fly-zones: 1}
  terms:
    - threats
    - {name: no-fly-zones, file: zones.geojson, margin: 20}
