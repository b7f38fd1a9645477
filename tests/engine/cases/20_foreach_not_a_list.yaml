graph: g
params: {behaviours: drop}
nodes:
  - foreach: {b: "${behaviours}"}
    nodes:
      - id: a_${b}
        type: test.Counter
