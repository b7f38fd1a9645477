# The novel objects of ch4 (thesis: categorised by sight alone): the experimenter puts each
# object on the table and the robot takes one RGB-D view of it. Format: docs/hal.md.
protocol: ch4_novel
objects: ch4_novel
blocks: [small_block]
trials: 1
order: object_by_object
look_first: false
sequence:
  - {behaviour: look, record: [rgbd]}
# The ZCam of chapter 4's one-arm platform (thesis §4.1: a WAM on a wooden platform; the camera's
# placement is not given). On the robot's head (51 degrees down, 0.65 m behind the object) the
# near wall hides 60-90 % of a bucket's bottom, and a block inside is not seen to move with it;
# from above the table, 0.25 m in front of the object, it sees into every container (ZCamMount.*).
zcam: {eye: [0.30, -0.05, 1.30], look_at: [0.55, -0.10, 0.0]}
