# town02: compact European-style town, stand-in for CARLA Town02 (the training town).
# ~200 m x 200 m, one lane each way, T-junctions only, signals at the eight junctions
# where a street meets the perimeter or the central avenue (CARLA's Town02 signals
# nearly every junction); the two side-street junctions m50 and m150 give way by priority.
name: town02
description: compact residential/commercial town, T-junctions, 1+1 lanes (CARLA Town02 stand-in)
defaults: {lanes: 1, speed_kmh: 30, sidewalk: true}
spawn_points: 101
routes: 10
seed: 2
nodes:
  sw: [0, 0]
  se: [200, 0]
  ne: [200, 200]
  nw: [0, 200]
  b50: [50, 0]
  b100: [100, 0]
  b150: [150, 0]
  t50: [50, 200]
  t100: [100, 200]
  t150: [150, 200]
  l70: [0, 70]
  r130: [200, 130]
  c70: [100, 70]
  c130: [100, 130]
  m50: [50, 70]
  m150: [150, 130]
traffic_lights: [b100, b150, t50, t100, l70, r130, c70, c130]
character: {junction_arms: [3], lanes_per_direction: [1]}
roads:
  # perimeter
  - {from: sw, to: b50, priority: 2}
  - {from: b50, to: b100, priority: 2}
  - {from: b100, to: b150, priority: 2}
  - {from: b150, to: se, priority: 2}
  - {from: se, to: r130, priority: 2}
  - {from: r130, to: ne, priority: 2}
  - {from: ne, to: t150, priority: 2}
  - {from: t150, to: t100, priority: 2}
  - {from: t100, to: t50, priority: 2}
  - {from: t50, to: nw, priority: 2}
  - {from: nw, to: l70, priority: 2}
  - {from: l70, to: sw, priority: 2}
  # central avenue and side streets
  - {from: b100, to: c70, priority: 2}
  - {from: c70, to: c130, priority: 2}
  - {from: c130, to: t100, priority: 2}
  - {from: l70, to: m50}
  - {from: m50, to: c70}
  - {from: m50, to: t50}
  - {from: c130, to: m150}
  - {from: m150, to: r130}
  - {from: b150, to: m150}
bend_speeds: true
