graph: g
params: {behaviours: []}
nodes:
  - foreach: {b: "${behaviours}"}
    nodes:
      - id: a_${b}
        type: test.Counter
