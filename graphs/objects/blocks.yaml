# Blocks the robot drops into the objects. shape: box (size [x, y, z]) or sphere (size: diameter).
# small_block: the small plastic block of chapters 4-5; the other five are the blocks of chapter 6
# (Fig. 6.2). Masses and sizes are those of the everyday items (a tennis ball is 6.7 cm, 58 g; a
# Mega Bloks 2x2 brick about 3.2 x 3.2 x 2.4 cm).
# Colours: chapter 6 tracks the block, the object and the hand by colour alone, so each block's
# hue lies at least 21 degrees (as the camera shows it) from every chapter-6 object's and from the
# hand's (tests/hal/colour_separation_test.cc): a yellow-green tennis ball and Mega Bloks brick
# (the baskets are tan), a blue rubber ball (the red bucket), a violet purple block (the purple
# bucket is a redder purple).
set: blocks
blocks:
  - {name: small_block,  shape: box,    size: [0.04, 0.04, 0.04],   mass: 0.040, material: plastic,   colour: [0.15, 0.35, 0.85]}
  - {name: tennis_ball,  shape: sphere, size: 0.067,                mass: 0.058, material: rubber,    colour: [0.70, 0.89, 0.12]}
  - {name: rubber_ball,  shape: sphere, size: 0.055,                mass: 0.060, material: rubber,    colour: [0.11, 0.33, 0.79]}
  - {name: mega_block,   shape: box,    size: [0.064, 0.032, 0.040], mass: 0.025, material: plastic,   colour: [0.68, 0.93, 0.03]}
  - {name: foam_cube,    shape: box,    size: [0.05, 0.05, 0.05],   mass: 0.006, material: foam,      colour: [0.20, 0.70, 0.30]}
  - {name: purple_block, shape: box,    size: [0.045, 0.045, 0.045], mass: 0.050, material: wood,     colour: [0.33, 0.11, 0.60]}
