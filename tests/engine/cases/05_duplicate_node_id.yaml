graph: g
nodes:
  - id: a
    type: test.Counter
  - id: a
    type: test.Counter
