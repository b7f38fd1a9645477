graph: g
nodes:
  - type: test.Counter
