# Chapter 5, Fig. 5.15: 30 novel objects, 15 containers of various shapes, sizes and materials
# and the same 15 flipped. The thesis names the mixing bowl (its one misclassified object) and a
# flower pot; the others are plausible household containers. Format: ch4.yaml.
set: ch5_novel
poses: [upright, flipped]
labels: {upright: container, flipped: non-container}
objects:
  - {name: mixing_bowl,       shape: round, height: 0.11, top: 0.26, bottom: 0.13, wall: 0.006, base: 0.008, mass: 0.45, material: metal, colour: [0.80, 0.80, 0.82]}
  - {name: flower_pot,        shape: round, height: 0.13, top: 0.15, bottom: 0.10, wall: 0.010, base: 0.012, mass: 0.70, material: terracotta, colour: [0.72, 0.35, 0.20]}
  - {name: blue_bucket,       shape: round, height: 0.20, top: 0.24, bottom: 0.20, wall: 0.008, base: 0.010, mass: 0.35, material: plastic, colour: [0.10, 0.25, 0.75]}
  - {name: yellow_pail,       shape: round, height: 0.16, top: 0.18, bottom: 0.15, wall: 0.008, base: 0.010, mass: 0.22, material: plastic, colour: [0.95, 0.80, 0.10]}
  - {name: laundry_basket,    shape: rectangular, height: 0.16, top: [0.30, 0.22], bottom: [0.26, 0.18], wall: 0.008, base: 0.010, mass: 0.40, material: plastic, colour: [0.85, 0.85, 0.90]}
  - {name: wicker_tray,       shape: rectangular, height: 0.08, top: [0.28, 0.20], bottom: [0.25, 0.17], wall: 0.010, base: 0.010, mass: 0.20, material: wicker, colour: [0.60, 0.42, 0.22]}
  - {name: paint_can,         shape: round, height: 0.19, top: 0.17, bottom: 0.17, wall: 0.008, base: 0.008, mass: 0.35, material: metal, colour: [0.75, 0.75, 0.78]}
  - {name: coffee_tin,        shape: round, height: 0.16, top: 0.13, bottom: 0.13, wall: 0.008, base: 0.008, mass: 0.20, material: metal, colour: [0.20, 0.25, 0.55]}
  - {name: ceramic_bowl,      shape: round, height: 0.08, top: 0.18, bottom: 0.10, wall: 0.008, base: 0.010, mass: 0.45, material: ceramic, colour: [0.85, 0.80, 0.65]}
  - {name: foam_cooler,       shape: rectangular, height: 0.18, top: [0.28, 0.20], bottom: [0.26, 0.18], wall: 0.018, base: 0.018, mass: 0.08, material: styrofoam, colour: [0.95, 0.95, 0.93]}
  - {name: orange_bucket,     shape: round, height: 0.22, top: 0.26, bottom: 0.21, wall: 0.008, base: 0.010, mass: 0.40, material: plastic, colour: [0.95, 0.45, 0.08]}
  - {name: waste_basket,      shape: rectangular, height: 0.26, top: [0.24, 0.18], bottom: [0.20, 0.15], wall: 0.008, base: 0.010, mass: 0.35, material: plastic, colour: [0.30, 0.30, 0.32]}
  - {name: rubber_tub,        shape: round, height: 0.12, top: 0.25, bottom: 0.21, wall: 0.010, base: 0.010, mass: 0.40, material: rubber, colour: [0.15, 0.35, 0.20]}
  - {name: bread_basket,      shape: round, height: 0.10, top: 0.24, bottom: 0.18, wall: 0.010, base: 0.010, mass: 0.15, material: wicker, colour: [0.75, 0.58, 0.35]}
  - {name: food_container,    shape: rectangular, height: 0.10, top: [0.20, 0.15], bottom: [0.18, 0.13], wall: 0.008, base: 0.010, mass: 0.12, material: plastic, colour: [0.95, 0.95, 0.95]}
