# town05: stand-in for CARLA Town05: a square grid of four-arm junctions with 2-3 lanes
# per direction, signals at the inner junctions, and a bridge that carries a north-south
# street over the first east-west arterial (a grade-separated crossing, z up to 7 m).
name: town05
description: square grid, 2-3 lanes per direction, signalised cross junctions, one bridge
defaults: {lanes: 2, speed_kmh: 40, sidewalk: true}
spawn_points: 120
routes: 10
seed: 5
character: {junction_arms: [4], lanes_per_direction: [2, 3], bridge: true}
nodes:
  n00: [0, 0]
  n01: [0, 110]
  n02: [0, 220]
  n03: [0, 330]
  n10: [110, 0]
  n11: [110, 110]
  n12: [110, 220]
  n13: [110, 330]
  n20: [220, 0]
  n21: [220, 110]
  n22: [220, 220]
  n23: [220, 330]
  n30: [330, 0]
  n31: [330, 110]
  n32: [330, 220]
  n33: [330, 330]
  bs: [165, 0]
  bn: [165, 220]
traffic_lights: [n11, n21, n12, n22]
roads:
  - {from: n00, to: n10, lanes: 2, priority: 3}
  - {from: n10, to: bs, lanes: 2, priority: 3}
  - {from: bs, to: n20, lanes: 2, priority: 3}
  - {from: n20, to: n30, lanes: 2, priority: 3}
  - {from: n01, to: n11, lanes: 3, priority: 3}
  - {from: n11, to: n21, lanes: 3, priority: 3}
  - {from: n21, to: n31, lanes: 3, priority: 3}
  - {from: n02, to: n12, lanes: 3, priority: 3}
  - {from: n12, to: bn, lanes: 3, priority: 3}
  - {from: bn, to: n22, lanes: 3, priority: 3}
  - {from: n22, to: n32, lanes: 3, priority: 3}
  - {from: n03, to: n13, lanes: 2, priority: 3}
  - {from: n13, to: n23, lanes: 2, priority: 3}
  - {from: n23, to: n33, lanes: 2, priority: 3}
  - {from: n00, to: n01, priority: 2}
  - {from: n01, to: n02, priority: 2}
  - {from: n02, to: n03, priority: 2}
  - {from: n10, to: n11, priority: 2}
  - {from: n11, to: n12, priority: 2}
  - {from: n12, to: n13, priority: 2}
  - {from: n20, to: n21, priority: 2}
  - {from: n21, to: n22, priority: 2}
  - {from: n22, to: n23, priority: 2}
  - {from: n30, to: n31, priority: 2}
  - {from: n31, to: n32, priority: 2}
  - {from: n32, to: n33, priority: 2}
  - {from: bs, to: bn, lanes: 1, speed_kmh: 30, sidewalk: false, disallow: pedestrian, shape: [[165, 40, 4], [165, 80, 7], [165, 140, 7], [165, 180, 4]]}
bend_speeds: true
