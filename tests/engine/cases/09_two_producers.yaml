graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x}
  - id: b
    type: test.Counter
    outputs: {out: x}
