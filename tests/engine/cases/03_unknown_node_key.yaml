graph: g
nodes:
  - id: a
    type: test.Counter
    param: {count: 3}
