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
