graph: g
nodes:
  - id: a
    type: test.Counter
    params: {count: many}
