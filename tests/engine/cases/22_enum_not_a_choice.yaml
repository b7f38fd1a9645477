graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x}
  - id: s
    type: test.Scale
    params: {mode: negative}
    inputs: {in: x}
