graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {output: x}
