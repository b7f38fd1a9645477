# The novel objects of ch5 (thesis: categorised by sight alone): the experimenter puts each
# object on the table and the robot takes one RGB-D view of it. Format: docs/hal.md.
protocol: ch5_novel
objects: ch5_novel
blocks: [small_block]
trials: 1
order: object_by_object
look_first: false
sequence:
  - {behaviour: look, record: [rgbd]}
