# Chapter 4, Fig. 4.7: 20 novel objects (10 containers and 10 non-containers) that the robot only
# looked at. The thesis names only the flower pot (its one misclassified object); the other nine
# are plausible household containers of the same kind, each also shown flipped. Format: ch4.yaml.
set: ch4_novel
poses: [upright, flipped]
labels: {upright: container, flipped: non-container}
objects:
  - {name: flower_pot,        shape: round, height: 0.15, top: 0.17, bottom: 0.12, wall: 0.010, base: 0.012, mass: 0.90, material: terracotta, colour: [0.70, 0.32, 0.18]}
  - {name: blue_bucket,       shape: round, height: 0.20, top: 0.24, bottom: 0.20, wall: 0.008, base: 0.010, mass: 0.35, material: plastic, colour: [0.10, 0.25, 0.75]}
  - {name: yellow_pail,       shape: round, height: 0.16, top: 0.18, bottom: 0.15, wall: 0.008, base: 0.010, mass: 0.22, material: plastic, colour: [0.95, 0.80, 0.10]}
  - {name: orange_bowl,       shape: round, height: 0.09, top: 0.22, bottom: 0.12, wall: 0.008, base: 0.010, mass: 0.18, material: plastic, colour: [0.95, 0.45, 0.08]}
  - {name: black_tub,         shape: rectangular, height: 0.14, top: [0.26, 0.20], bottom: [0.22, 0.16], wall: 0.008, base: 0.010, mass: 0.30, material: plastic, colour: [0.08, 0.08, 0.08]}
  - {name: white_storage_box, shape: rectangular, height: 0.15, top: [0.25, 0.18], bottom: [0.25, 0.18], wall: 0.008, base: 0.010, mass: 0.32, material: plastic, colour: [0.90, 0.90, 0.92]}
  - {name: metal_can,         shape: round, height: 0.18, top: 0.16, bottom: 0.16, wall: 0.008, base: 0.008, mass: 0.40, material: metal, colour: [0.70, 0.70, 0.72]}
  - {name: ceramic_bowl,      shape: round, height: 0.08, top: 0.18, bottom: 0.10, wall: 0.008, base: 0.010, mass: 0.45, material: ceramic, colour: [0.85, 0.80, 0.65]}
  - {name: pink_bucket,       shape: round, height: 0.17, top: 0.21, bottom: 0.17, wall: 0.008, base: 0.010, mass: 0.25, material: plastic, colour: [0.90, 0.40, 0.60]}
  - {name: green_basket,      shape: rectangular, height: 0.12, top: [0.24, 0.18], bottom: [0.20, 0.14], wall: 0.008, base: 0.010, mass: 0.25, material: plastic, colour: [0.20, 0.65, 0.30]}
