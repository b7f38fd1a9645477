graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x}
  - id: s
    type: test.Sink
    inputs: {inn: x}
