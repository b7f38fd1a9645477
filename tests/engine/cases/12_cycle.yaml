graph: g
nodes:
  - id: a
    type: test.Counter
    outputs: {out: x}
  - id: add
    type: test.Add
    inputs: {a: x, b: z}
    outputs: {sum: y}
  - id: scale
    type: test.Scale
    inputs: {in: y}
    outputs: {out: z}
