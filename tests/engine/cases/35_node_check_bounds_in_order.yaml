graph: g
nodes:
  - {id: outcomes, type: cluster.XMeans, params: {k_min: 4, k_max: 3}, inputs: {points: features}}
  - id: unify
    type: cluster.Consensus
    params: {k_min: 5, k_max: 2}
    inputs: {labelings: [outcomes_labels]}
