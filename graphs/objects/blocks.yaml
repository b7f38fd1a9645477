# Blocks the robot drops into the objects. shape: box (size [x, y, z]) or sphere (size: diameter).
# small_block: the small plastic block of chapters 4-5; the other five are the blocks of chapter 6
# (Fig. 6.2). Masses and sizes are those of the everyday items (a tennis ball is 6.7 cm, 58 g; a
# Mega Bloks 2x2 brick about 3.2 x 3.2 x 2.4 cm).
set: blocks
blocks:
  - {name: small_block,  shape: box,    size: [0.04, 0.04, 0.04],   mass: 0.040, material: plastic,   colour: [0.15, 0.35, 0.85]}
  - {name: tennis_ball,  shape: sphere, size: 0.067,                mass: 0.058, material: rubber,    colour: [0.80, 0.90, 0.15]}
  - {name: rubber_ball,  shape: sphere, size: 0.055,                mass: 0.060, material: rubber,    colour: [0.85, 0.15, 0.20]}
  - {name: mega_block,   shape: box,    size: [0.064, 0.032, 0.040], mass: 0.025, material: plastic,   colour: [0.95, 0.80, 0.05]}
  - {name: foam_cube,    shape: box,    size: [0.05, 0.05, 0.05],   mass: 0.006, material: foam,      colour: [0.20, 0.70, 0.30]}
  - {name: purple_block, shape: box,    size: [0.045, 0.045, 0.045], mass: 0.050, material: wood,     colour: [0.45, 0.15, 0.60]}
