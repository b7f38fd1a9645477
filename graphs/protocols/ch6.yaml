# Chapter 6 (thesis §6.3): each of the 20 objects with each of the 5 blocks (100 trials): grasp
# the block, wave it 4 times, drop it above the object (uniform 10 x 10 cm), grasp the object,
# wave it 4 times, drop it. The whole trial is filmed by a head colour camera at 15 fps; the
# hand, the block and the object are tracked by colour. Format: docs/hal.md.
protocol: ch6
objects: ch6
blocks: [tennis_ball, rubber_ball, mega_block, foam_cube, purple_block]
trials: 1
order: object_by_object
drop_points: ch6
grasp_assist: true
look_first: false
colours:
  hand: {h: [158, 169], s: [110, 255], v: [60, 255]}   # the hand's magenta (sRGB hue 328 deg = 164; the candy basket is at 175, the purple bucket at 150)
# The object is waved 6 cm above the table, not at the 15 cm chapter 5 lifts it to (the thesis
# gives no height): the lower it is held, the more steeply the head camera (0.7 m up, the object
# 0.6 m ahead) looks into it. A block on a bucket's bottom is 13-22 % in its sight at 6 cm, 2-6 %
# at 15 cm (HeadCamera.*); the deep, narrow flower pot hides its bottom either way, but of its 5
# trials with a block inside 5 had windows in which hand, block and object all depend on each
# other at 6 cm, 1 at 15 cm (a probe of flower_pot and red_bucket, seed 0; the block is glimpsed
# as the pot swings).
behaviour_params:
  grasp_object.lift: 0.06
record_trial: [camera]        # one interaction per trial: the whole ~40 s film
sequence: [grasp_block, wave, position_above, drop_block, reach_object, grasp_object, lift_object, wave, drop_object]
