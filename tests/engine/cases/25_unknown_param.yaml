graph: g
nodes:
  - id: a
    type: test.Counter
    params: {cout: 3}
