# town04: stand-in for CARLA Town04: a divided highway figure-8 with a town inside it.
# Each direction is its own 3-lane, 80 km/h carriageway, 14 m apart centre to centre; the
# lobes are 190 m-radius curves (2.6 m/s^2 at 80 km/h); where the figure-8 crosses itself
# one diagonal passes over the other on an 8 m overpass. Carriageway A leaves and joins
# through ramps inside the east lobe, where a 3 x 3 town grid lies (1+1 lanes, sidewalks,
# a signal in the middle); carriageway B through ramps to a junction north of the lobe,
# which an underpass (6 m below both carriageways) joins to the grid. Each on-ramp merges
# through a 4th lane that ends 70-110 m on.
name: town04
description: divided highway figure-8 (3 lanes per direction, an overpass, merge lanes) with a town grid
  inside
defaults: {lanes: 1, speed_kmh: 30, sidewalk: true}
spawn_points: 120
routes: 10
seed: 4
route_max_m: 500
character: {highway_lanes: 3, highway_speed_kmh: 80, figure_eight: true, divided: true}
nodes:
  aw1: [320.6, 439.3]
  aw2: [320.6, 160.7]
  ae1: [589.3, 429.4]
  ae2: [589.3, 170.6]
  a_off: [766.06, 476.76]
  a_on: [877.18, 208.5]
  a_merge: [796.04, 134.15]
  bw1: [310.7, 429.4]
  bw2: [310.7, 170.6]
  be1: [579.4, 439.3]
  be2: [579.4, 160.7]
  b_off: [858.0, 439.3]
  b_on: [667.71, 490.29]
  b_merge: [605.71, 461.37]
  g00: [650, 230]
  g01: [650, 300]
  g02: [650, 370]
  g10: [720, 230]
  g11: [720, 300]
  g12: [720, 370]
  g20: [790, 230]
  g21: [790, 300]
  g22: [790, 370]
  o1: [790, 590]
traffic_lights: [g11]
roads:
- from: aw1
  to: aw2
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [305.28, 453.1]
  - [288.59, 465.22]
  - [270.74, 475.53]
  - [251.9, 483.92]
  - [232.29, 490.29]
  - [212.12, 494.57]
  - [191.61, 496.73]
  - [170.99, 496.73]
  - [150.48, 494.57]
  - [130.31, 490.29]
  - [110.7, 483.92]
  - [91.86, 475.53]
  - [74.01, 465.22]
  - [57.32, 453.1]
  - [42.0, 439.3]
  - [28.2, 423.98]
  - [16.08, 407.29]
  - [5.77, 389.44]
  - [-2.62, 370.6]
  - [-8.99, 350.99]
  - [-13.27, 330.82]
  - [-15.43, 310.31]
  - [-15.43, 289.69]
  - [-13.27, 269.18]
  - [-8.99, 249.01]
  - [-2.62, 229.4]
  - [5.77, 210.56]
  - [16.08, 192.71]
  - [28.2, 176.02]
  - [42.0, 160.7]
  - [57.32, 146.9]
  - [74.01, 134.78]
  - [91.86, 124.47]
  - [110.7, 116.08]
  - [130.31, 109.71]
  - [150.48, 105.43]
  - [170.99, 103.27]
  - [191.61, 103.27]
  - [212.12, 105.43]
  - [232.29, 109.71]
  - [251.9, 116.08]
  - [270.74, 124.47]
  - [288.59, 134.78]
  - [305.28, 146.9]
- {from: aw2, to: ae1, lanes: 3, speed_kmh: 80, sidewalk: false, priority: 5, oneway: true, disallow: pedestrian
    bicycle}
- from: ae1
  to: a_off
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [603.53, 442.22]
  - [619.03, 453.48]
  - [635.62, 463.05]
  - [653.12, 470.85]
  - [671.34, 476.76]
  - [690.07, 480.75]
  - [709.12, 482.75]
  - [728.28, 482.75]
  - [747.33, 480.75]
- from: a_off
  to: a_on
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [784.81, 470.64]
  - [802.78, 462.54]
  - [819.78, 452.55]
  - [835.61, 440.79]
  - [850.08, 427.39]
  - [863.02, 412.52]
  - [874.29, 396.34]
  - [883.75, 379.04]
  - [891.3, 360.82]
  - [896.84, 341.9]
  - [900.31, 322.49]
  - [901.68, 302.82]
  - [900.92, 283.11]
  - [898.04, 263.61]
  - [893.09, 244.52]
  - [886.11, 226.08]
- from: a_on
  to: a_merge
  lanes: 4
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [864.85, 189.87]
  - [850.34, 172.88]
  - [833.87, 157.78]
  - [815.68, 144.81]
- from: a_merge
  to: ae2
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [777.18, 126.6]
  - [757.6, 121.18]
  - [737.54, 117.97]
  - [717.25, 117.01]
  - [696.97, 118.29]
  - [676.97, 121.82]
  - [657.48, 127.55]
  - [638.74, 135.39]
  - [620.99, 145.27]
  - [604.44, 157.05]
- from: ae2
  to: aw1
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [564.55, 195.35, 0.0]
  - [486.77, 273.13, 8.0]
  - [423.13, 336.77, 8.0]
  - [345.35, 414.55, 0.0]
- from: bw1
  to: be2
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [335.45, 404.65, 0.0]
  - [413.23, 326.87, 8.0]
  - [476.87, 263.23, 8.0]
  - [554.65, 185.45, 0.0]
- from: be2
  to: b_off
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [594.72, 146.9]
  - [611.41, 134.78]
  - [629.26, 124.47]
  - [648.1, 116.08]
  - [667.71, 109.71]
  - [687.88, 105.43]
  - [708.39, 103.27]
  - [729.01, 103.27]
  - [749.52, 105.43]
  - [769.69, 109.71]
  - [789.3, 116.08]
  - [808.14, 124.47]
  - [825.99, 134.78]
  - [842.68, 146.9]
  - [858.0, 160.7]
  - [871.8, 176.02]
  - [883.92, 192.71]
  - [894.23, 210.56]
  - [902.62, 229.4]
  - [908.99, 249.01]
  - [913.27, 269.18]
  - [915.43, 289.69]
  - [915.43, 310.31]
  - [913.27, 330.82]
  - [908.99, 350.99]
  - [902.62, 370.6]
  - [894.23, 389.44]
  - [883.92, 407.29]
  - [871.8, 423.98]
- from: b_off
  to: b_on
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [842.68, 453.1]
  - [825.99, 465.22]
  - [808.14, 475.53]
  - [789.3, 483.92]
  - [769.69, 490.29]
  - [749.52, 494.57]
  - [729.01, 496.73]
  - [708.39, 496.73]
  - [687.88, 494.57]
- from: b_on
  to: b_merge
  lanes: 4
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [645.97, 483.08]
  - [625.2, 473.4]
- from: b_merge
  to: be1
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [592.07, 450.91]
- {from: be1, to: bw2, lanes: 3, speed_kmh: 80, sidewalk: false, priority: 5, oneway: true, disallow: pedestrian
    bicycle}
- from: bw2
  to: bw1
  lanes: 3
  speed_kmh: 80
  sidewalk: false
  priority: 5
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [296.47, 157.78]
  - [280.97, 146.52]
  - [264.38, 136.95]
  - [246.88, 129.15]
  - [228.66, 123.24]
  - [209.93, 119.25]
  - [190.88, 117.25]
  - [171.72, 117.25]
  - [152.67, 119.25]
  - [133.94, 123.24]
  - [115.72, 129.15]
  - [98.22, 136.95]
  - [81.63, 146.52]
  - [66.13, 157.78]
  - [51.9, 170.6]
  - [39.08, 184.83]
  - [27.82, 200.33]
  - [18.25, 216.92]
  - [10.45, 234.42]
  - [4.54, 252.64]
  - [0.55, 271.37]
  - [-1.45, 290.42]
  - [-1.45, 309.58]
  - [0.55, 328.63]
  - [4.54, 347.36]
  - [10.45, 365.58]
  - [18.25, 383.08]
  - [27.82, 399.67]
  - [39.08, 415.17]
  - [51.9, 429.4]
  - [66.13, 442.22]
  - [81.63, 453.48]
  - [98.22, 463.05]
  - [115.72, 470.85]
  - [133.94, 476.76]
  - [152.67, 480.75]
  - [171.72, 482.75]
  - [190.88, 482.75]
  - [209.93, 480.75]
  - [228.66, 476.76]
  - [246.88, 470.85]
  - [264.38, 463.05]
  - [280.97, 453.48]
  - [296.47, 442.22]
- from: a_off
  to: g22
  lanes: 1
  speed_kmh: 50
  sidewalk: false
  priority: 2
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [782, 445]
- from: g20
  to: a_on
  lanes: 1
  speed_kmh: 50
  sidewalk: false
  priority: 2
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [840, 236]
- from: b_off
  to: o1
  lanes: 1
  speed_kmh: 50
  sidewalk: false
  priority: 2
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [845, 500]
  - [815, 565]
- from: o1
  to: b_on
  lanes: 1
  speed_kmh: 50
  sidewalk: false
  priority: 2
  oneway: true
  disallow: pedestrian bicycle
  shape:
  - [750, 580]
  - [700, 545]
- from: o1
  to: g22
  speed_kmh: 40
  sidewalk: false
  disallow: pedestrian bicycle
  priority: 2
  shape:
  - [790, 550, 0.0]
  - [790, 525, -6.0]
  - [790, 440, -6.0]
  - [790, 410, 0.0]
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
bend_speeds: true
