graph: g
nodes:
  - id: a
    type: test.Countr
