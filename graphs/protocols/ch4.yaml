# Chapter 4 (thesis §4.3): drop a block near the object, then push the object 10 cm with an open
# hand toward self or toward the right (drawn per trial); RGB-D recorded during the push only.
# About 5% of drops roll off the table: the experimenter puts the block back where it fell off.
# Format: docs/hal.md, "Protocols".
protocol: ch4
objects: ch4
blocks: [small_block]
trials: 100
order: round_robin
drop_points: ch4          # uniform over 40 x 40 cm around the object's centre
grasp_assist: true
replace_block: true
sequence:
  - grasp_block
  - position_above
  - drop_block
  - {behaviour: push, record: [rgbd]}
# The ZCam of chapter 4's one-arm platform (thesis §4.1: a WAM on a wooden platform; the camera's
# placement is not given). On the robot's head (51 degrees down, 0.65 m behind the object) the
# near wall hides 60-90 % of a bucket's bottom, and a block inside is not seen to move with it;
# from above the table, 0.25 m in front of the object, it sees into every container (ZCamMount.*).
zcam: {eye: [0.30, -0.05, 1.30], look_at: [0.55, -0.10, 0.0]}
