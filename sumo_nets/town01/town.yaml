# town01: small simple town, stand-in for CARLA Town01.
# ~400 m x 330 m, one lane each way, T-junctions only (the grid is staggered so that no
# street crosses another), signals at the six junctions on the perimeter and the two
# central ones (CARLA's Town01 signals nearly every junction); the four other inner
# junctions give way by priority.
name: town01
description: small simple town, T-junctions only, 1+1 lanes (CARLA Town01 stand-in)
defaults: {lanes: 1, speed_kmh: 30, sidewalk: true}
spawn_points: 80
routes: 10
seed: 1
nodes:
  c00: [0, 0]
  c10: [400, 0]
  c11: [400, 330]
  c01: [0, 330]
  b130: [130, 0]
  b270: [270, 0]
  t130: [130, 330]
  t270: [270, 330]
  l165: [0, 165]
  r220: [400, 220]
  v130_110: [130, 110]
  v130_165: [130, 165]
  v130_240: [130, 240]
  v270_110: [270, 110]
  v270_220: [270, 220]
  v270_240: [270, 240]
traffic_lights: [b130, b270, t130, t270, l165, r220, v130_165, v270_220]
character: {junction_arms: [3], lanes_per_direction: [1]}
roads:
  - {from: c00, to: b130, priority: 2}
  - {from: b130, to: b270, priority: 2}
  - {from: b270, to: c10, priority: 2}
  - {from: c10, to: r220, priority: 2}
  - {from: r220, to: c11, priority: 2}
  - {from: c11, to: t270, priority: 2}
  - {from: t270, to: t130, priority: 2}
  - {from: t130, to: c01, priority: 2}
  - {from: c01, to: l165, priority: 2}
  - {from: l165, to: c00, priority: 2}
  - {from: b130, to: v130_110, priority: 2}
  - {from: v130_110, to: v130_165, priority: 2}
  - {from: v130_165, to: v130_240, priority: 2}
  - {from: v130_240, to: t130, priority: 2}
  - {from: b270, to: v270_110, priority: 2}
  - {from: v270_110, to: v270_220, priority: 2}
  - {from: v270_220, to: v270_240, priority: 2}
  - {from: v270_240, to: t270, priority: 2}
  - {from: l165, to: v130_165}
  - {from: v130_110, to: v270_110}
  - {from: v130_240, to: v270_240}
  - {from: v270_220, to: r220}
bend_speeds: true
