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
