# Chapter 5 (Griffith et al., IEEE TAMD 2012), Fig. 5.3: ten containers of plastic, metal, wicker
# and foam, each flipped to make a non-container. Tall, short, rectangular and round. Dimensions
# are plausible estimates (the thesis gives none); every object fits the BarrettHand's grasp.
# Format: ch4.yaml.
set: ch5
poses: [upright, flipped]
labels: {upright: container, flipped: non-container}
objects:
  - {name: wicker_basket,    shape: round, height: 0.14, top: 0.26, bottom: 0.21, wall: 0.010, base: 0.010, mass: 0.30, material: wicker, colour: [0.62, 0.45, 0.25]}
  - {name: metal_trash_can,  shape: round, height: 0.28, top: 0.21, bottom: 0.19, wall: 0.008, base: 0.008, mass: 0.80, material: metal, colour: [0.65, 0.66, 0.68]}
  - {name: potpourri_basket, shape: round, height: 0.09, top: 0.22, bottom: 0.18, wall: 0.010, base: 0.010, mass: 0.15, material: wicker, colour: [0.72, 0.55, 0.32]}
  - {name: flower_pot,       shape: round, height: 0.15, top: 0.17, bottom: 0.12, wall: 0.010, base: 0.012, mass: 0.90, material: terracotta, colour: [0.70, 0.32, 0.18]}
  - {name: bed_riser,        shape: rectangular, height: 0.10, top: [0.11, 0.11], bottom: [0.16, 0.16], wall: 0.012, base: 0.015, mass: 0.35, material: plastic, colour: [0.15, 0.15, 0.15]}
  - {name: purple_bucket,    shape: round, height: 0.17, top: 0.21, bottom: 0.17, wall: 0.008, base: 0.010, mass: 0.25, material: plastic, colour: [0.45, 0.15, 0.60]}
  - {name: styrofoam_bucket, shape: round, height: 0.18, top: 0.23, bottom: 0.19, wall: 0.015, base: 0.015, mass: 0.06, material: styrofoam, colour: [0.95, 0.95, 0.95]}
  - {name: car_trash_can,    shape: rectangular, height: 0.20, top: [0.20, 0.14], bottom: [0.16, 0.11], wall: 0.008, base: 0.010, mass: 0.25, material: plastic, colour: [0.10, 0.10, 0.12]}
  - {name: green_bucket,     shape: round, height: 0.19, top: 0.24, bottom: 0.19, wall: 0.008, base: 0.010, mass: 0.30, material: plastic, colour: [0.10, 0.55, 0.15]}
  - {name: red_bucket,       shape: round, height: 0.19, top: 0.24, bottom: 0.19, wall: 0.008, base: 0.010, mass: 0.30, material: plastic, colour: [0.80, 0.08, 0.06]}
