# set: trails=3
graph: g
params: {trials: 5}
nodes:
  - id: a
    type: test.Counter
    params: {count: "${trials}"}
