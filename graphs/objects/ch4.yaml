# Chapter 4 (Griffith et al., ICDL 2009), Fig. 4.1: five containers, flipped to make the
# non-containers. Dimensions are plausible real sizes estimated from the photographs (the thesis
# gives none). Format (grounded::sim::load_object_set):
#   shape: round | rectangular; top/bottom: outer diameter (round) or [x, y] (rectangular) in
#   metres at the rim and at the base (different = tapered); height: outer height; wall: wall
#   thickness; base: bottom thickness; mass in kg; material from graphs/materials.yaml; colour
#   linear RGB 0..1. Each object is loaded once per pose listed in `poses`; `labels` gives the
#   ground-truth category of each pose (evaluation and tests only).
set: ch4
poses: [upright, flipped]
labels: {upright: container, flipped: non-container}
objects:
  - {name: big_red_bucket,     shape: round, height: 0.25, top: 0.30, bottom: 0.25, wall: 0.008, base: 0.010, mass: 0.50, material: plastic, colour: [0.80, 0.08, 0.06]}
  - {name: big_green_bucket,   shape: round, height: 0.23, top: 0.28, bottom: 0.23, wall: 0.008, base: 0.010, mass: 0.45, material: plastic, colour: [0.10, 0.55, 0.15]}
  - {name: small_purple_bucket, shape: round, height: 0.14, top: 0.19, bottom: 0.15, wall: 0.008, base: 0.010, mass: 0.20, material: plastic, colour: [0.45, 0.15, 0.60]}
  - {name: small_red_bucket,   shape: round, height: 0.13, top: 0.18, bottom: 0.14, wall: 0.008, base: 0.010, mass: 0.18, material: plastic, colour: [0.85, 0.12, 0.10]}
  - {name: small_white_bowl,   shape: round, height: 0.08, top: 0.20, bottom: 0.11, wall: 0.008, base: 0.010, mass: 0.15, material: plastic, colour: [0.92, 0.92, 0.90]}
