# town03: larger urban map, stand-in for CARLA Town03: a two-lane four-arm roundabout in the
# centre, 2+2-lane arterials as its spokes, a signalised five-arm junction in the
# north-east, a signalised multi-lane four-way junction in the south-east, and a short
# tunnel in the west that takes a street under the ring road (6 m below it).
name: town03
description: urban map with a two-lane roundabout, a five-arm junction, a multi-lane 4-way junction, a tunnel and 2+2-lane arterials
defaults: {lanes: 1, speed_kmh: 40, sidewalk: true}
spawn_points: 120
routes: 10
seed: 3
roundabouts:
  - center: [200, 200]
    radius: 30
    lanes: 2
    speed_kmh: 30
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
  # the south-east four-way junction's two new arms, joined into a loop
  q1: [460, 70]
  q2: [330, -60]
  q3: [460, -60]
  # the tunnel street: from the west edge of town under the ring road (x = 70) to a
  # T-junction on the western spoke
  t0: [-40, 130]
  m1: [130, 200]
traffic_lights: [five, w1, e1, se]
character: {roundabout: true, roundabout_lanes: 2, max_junction_arms: 5, arterial_lanes: 2, tunnel: true}
roads:
  # 2+2 arterials: the roundabout's spokes
  - {from: rE, to: e1, lanes: 2, speed_kmh: 50, priority: 3}
  - {from: rW, to: m1, lanes: 2, speed_kmh: 50, priority: 3}
  - {from: m1, to: w1, lanes: 2, speed_kmh: 50, priority: 3}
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
  # the multi-lane four-way junction at se (2+2 lanes on every arm)
  - {from: se, to: q1, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: se, to: q2, lanes: 2, speed_kmh: 50, priority: 2}
  - {from: q1, to: q3}
  - {from: q2, to: q3}
  # the tunnel: down to -6 m under the ring road's western side, up again to m1
  - {from: t0, to: m1, speed_kmh: 40, shape: [[10, 130, -6], [110, 130, -6], [125, 160]]}
  - {from: t0, to: sw}
bend_speeds: true
