graph: broken
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x
