graph: g
nodes:
  - id: s
    type: test.Sink
