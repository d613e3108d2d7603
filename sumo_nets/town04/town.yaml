# town04: stand-in for CARLA Town04: a small town beside a multi-lane highway loop.
# The loop is an octagon of 3+3-lane, 90 km/h carriageways; one-way ramps join it to a
# 3 x 3 town grid east of it (1+1 lanes, sidewalks, a signal in the middle).
name: town04
description: highway loop (3 lanes per direction) with ramps into a small town grid
defaults: {lanes: 1, speed_kmh: 30, sidewalk: true}
spawn_points: 120
routes: 10
seed: 4
route_max_m: 500
character: {highway_lanes: 3, highway_speed_kmh: 90}
nodes:
  h0: [520.0, 300.0]
  h1: [455.6, 455.6]
  h2: [300.0, 520.0]
  h3: [144.4, 455.6]
  h4: [80.0, 300.0]
  h5: [144.4, 144.4]
  h6: [300.0, 80.0]
  h7: [455.6, 144.4]
  g00: [600, 220]
  g01: [600, 300]
  g02: [600, 380]
  g10: [680, 220]
  g11: [680, 300]
  g12: [680, 380]
  g20: [760, 220]
  g21: [760, 300]
  g22: [760, 380]
traffic_lights: [g11]
roads:
  - {from: h0, to: h1, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h1, to: h2, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h2, to: h3, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h3, to: h4, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h4, to: h5, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h5, to: h6, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h6, to: h7, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h7, to: h0, lanes: 3, speed_kmh: 90, sidewalk: false, priority: 5, disallow: "pedestrian bicycle"}
  - {from: h1, to: g02, oneway: true, speed_kmh: 60, sidewalk: false, disallow: "pedestrian bicycle", priority: 2, shape: [[560, 420]]}
  - {from: g00, to: h7, oneway: true, speed_kmh: 60, sidewalk: false, disallow: "pedestrian bicycle", priority: 2, shape: [[560, 180]]}
  - {from: h0, to: g01, oneway: true, speed_kmh: 60, sidewalk: false, disallow: "pedestrian bicycle", priority: 2, shape: [[560, 296]]}
  - {from: g01, to: h0, oneway: true, speed_kmh: 60, sidewalk: false, disallow: "pedestrian bicycle", priority: 2, shape: [[560, 304]]}
  - {from: g00, to: g10}
  - {from: g00, to: g01}
  - {from: g01, to: g11}
  - {from: g01, to: g02}
  - {from: g02, to: g12}
  - {from: g10, to: g20}
  - {from: g10, to: g11}
  - {from: g11, to: g21}
  - {from: g11, to: g12}
  - {from: g12, to: g22}
  - {from: g20, to: g21}
  - {from: g21, to: g22}
