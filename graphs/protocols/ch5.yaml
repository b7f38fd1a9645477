# Chapter 5 (thesis §5.3): grasp the block, hold it above the object, then six behaviours, each
# recorded with audio and RGB-D: drop block, grasp object (the hand closing, 1 s; the reach to the
# rim before it and the lift after it are not recorded), move right (3 s), shake (4 s), flip (2 s),
# drop object (1 s). Round robin: one trial with each of the 20 objects, then the next.
# A failed object grasp repeats the trial (63 of 2000 in the thesis). Format: docs/hal.md.
protocol: ch5
objects: ch5
blocks: [small_block]
trials: 100
order: round_robin
drop_points: {kind: ch5, sd_per_width: 0.25}   # Gaussian, s.d. proportional to the object's width
grasp_assist: true
grasp_retries: 3
sequence:
  - grasp_block
  - position_above
  - {behaviour: drop_block,   record: [audio, rgbd]}
  - reach_object
  - {behaviour: grasp_object, record: [audio, rgbd]}
  - lift_object
  - {behaviour: move_right,   record: [audio, rgbd]}
  - {behaviour: shake,        record: [audio, rgbd]}
  - {behaviour: flip,         record: [audio, rgbd]}
  - {behaviour: drop_object,  record: [audio, rgbd]}
