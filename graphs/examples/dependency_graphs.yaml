graph: dependency_graphs
description: >
  Chapter-6 movement dependency graphs: a 0/1 movement CSV (frames x [hand, block,
  object], 15 fps) -> windowed G-test (45 frames, alpha 0.05) -> edges per window
  as CSV; the dependency-graph string is in results.json under "graphs".
nodes:
  - {id: read, type: io.ReadCsv, params: {path: ../data/movement_hbo.csv}, outputs: {table: movement}}
  - id: graphs
    type: movement.DependencyGraphs
    params: {window: 45, alpha: 0.05}
    inputs: {movement: movement}
    outputs: {edges: edges, counts: counts, sequences: codes}
  - {id: write_edges, type: io.WriteCsv, params: {path: edges.csv}, inputs: {in: edges}}
  - {id: write_counts, type: io.WriteCsv, params: {path: counts.csv}, inputs: {in: counts}}
  - {id: codes_json, type: io.WriteJson, inputs: {in: codes}}
