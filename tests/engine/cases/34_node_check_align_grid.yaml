graph: g
nodes:
  # Needleman-Wunsch costs are distances on the SOM's grid: with no model wired, the grid is needed
  - {id: without, type: seq.Align, inputs: {sequences: seqs}}
  - {id: short, type: seq.Align, params: {grid: [4]}, inputs: {sequences: seqs}}
