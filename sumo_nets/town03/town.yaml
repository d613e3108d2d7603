# town03: larger urban map, stand-in for CARLA Town03: a four-arm roundabout in the centre,
# 2+2-lane arterials as its spokes, a signalised five-arm junction in the north-east.
name: town03
description: urban map with a roundabout, a five-arm junction and 2+2-lane arterials
defaults: {lanes: 1, speed_kmh: 40, sidewalk: true}
spawn_points: 120
routes: 10
seed: 3
roundabouts:
  - center: [200, 200]
    radius: 20
    lanes: 1
    speed_kmh: 25
    nodes: [[rE, 0], [rN, 90], [rW, 180], [rS, 270]]
nodes:
  w1: [70, 200]
  e1: [330, 200]
  n1: [200, 330]
  s1: [200, 70]
  nw: [70, 330]
  five: [330, 330]
  sw: [70, 70]
  se: [330, 70]
  x1: [460, 330]
  y1: [330, 460]
  d1: [450, 450]
traffic_lights: [five, w1, e1]
character: {roundabout: true, max_junction_arms: 5, arterial_lanes: 2}
roads:
  # 2+2 arterials: the roundabout's spokes
  - {from: rE, to: e1, lanes: 2, speed_kmh: 50, priority: 3}
  - {from: rW, to: w1, lanes: 2, speed_kmh: 50, priority: 3}
  - {from: rN, to: n1, lanes: 2, speed_kmh: 50, priority: 3}
  - {from: rS, to: s1, lanes: 2, speed_kmh: 50, priority: 3}
  # ring road around them
  - {from: w1, to: nw, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: nw, to: n1, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: n1, to: five, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: five, to: e1, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: e1, to: se, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: se, to: s1, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: s1, to: sw, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: sw, to: w1, lanes: 2, speed_kmh: 50, priority: 2}
  # the five-arm junction's other three arms, joined into a loop
  - {from: five, to: x1}
  - {from: five, to: d1}
  - {from: five, to: y1}
  - {from: x1, to: d1}
  - {from: d1, to: y1}
