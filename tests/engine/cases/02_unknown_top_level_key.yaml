graph: g
node:
  - id: a
nodes:
  - id: a
    type: test.Counter
