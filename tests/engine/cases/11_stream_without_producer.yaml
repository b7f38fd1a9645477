graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: numbers}
  - id: s
    type: test.Sink
    inputs: {in: number}
