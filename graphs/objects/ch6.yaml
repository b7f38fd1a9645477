# Chapter 6, Fig. 6.2: ten containers of approximately the same height, each flipped to make a
# non-container. Dimensions are plausible estimates (the thesis gives none). Format: ch4.yaml.
set: ch6
poses: [upright, flipped]
labels: {upright: container, flipped: non-container}
objects:
  - {name: wicker_basket,    shape: round, height: 0.14, top: 0.26, bottom: 0.21, wall: 0.010, base: 0.010, mass: 0.30, material: wicker, colour: [0.62, 0.45, 0.25]}
  - {name: plant_basket,     shape: round, height: 0.14, top: 0.22, bottom: 0.17, wall: 0.010, base: 0.010, mass: 0.25, material: wicker, colour: [0.50, 0.38, 0.22]}
  - {name: potpourri_basket, shape: round, height: 0.12, top: 0.22, bottom: 0.18, wall: 0.010, base: 0.010, mass: 0.18, material: wicker, colour: [0.72, 0.55, 0.32]}
  - {name: flower_pot,       shape: round, height: 0.15, top: 0.17, bottom: 0.12, wall: 0.010, base: 0.012, mass: 0.90, material: terracotta, colour: [0.70, 0.32, 0.18]}
  - {name: bed_riser,        shape: rectangular, height: 0.13, top: [0.12, 0.12], bottom: [0.17, 0.17], wall: 0.012, base: 0.015, mass: 0.40, material: plastic, colour: [0.15, 0.15, 0.15]}
  - {name: purple_bucket,    shape: round, height: 0.15, top: 0.20, bottom: 0.16, wall: 0.008, base: 0.010, mass: 0.22, material: plastic, colour: [0.60, 0.13, 0.60]}
  - {name: styrofoam_bucket, shape: round, height: 0.15, top: 0.21, bottom: 0.17, wall: 0.015, base: 0.015, mass: 0.05, material: styrofoam, colour: [0.95, 0.95, 0.95]}
  - {name: candy_basket,     shape: round, height: 0.13, top: 0.20, bottom: 0.16, wall: 0.008, base: 0.010, mass: 0.15, material: plastic, colour: [0.89, 0.20, 0.28]}
  - {name: brown_bucket,     shape: round, height: 0.15, top: 0.20, bottom: 0.16, wall: 0.008, base: 0.010, mass: 0.22, material: plastic, colour: [0.40, 0.25, 0.12]}
  - {name: red_bucket,       shape: round, height: 0.15, top: 0.20, bottom: 0.16, wall: 0.008, base: 0.010, mass: 0.22, material: plastic, colour: [0.80, 0.08, 0.06]}
