graph: g
nodes:
  - id: a
    type: test.Counter
    params: {count: 2.5}
