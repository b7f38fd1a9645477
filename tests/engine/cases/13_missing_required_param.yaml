graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x}
  - id: f
    type: test.Fail
    inputs: {in: x}
