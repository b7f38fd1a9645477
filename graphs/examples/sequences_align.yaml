graph: sequences_align
description: >
  State sequences from a text file (graphs/data/sequences.txt, 3x3 SOM grid)
  aligned all-pairs with Needleman-Wunsch: costs and similarities as CSV.
nodes:
  - {id: read, type: io.ReadSequences, params: {path: ../data/sequences.txt}, outputs: {sequences: seqs}}
  - {id: cost, type: seq.Align, params: {grid: [3, 3], output: cost}, inputs: {sequences: seqs}, outputs: {matrix: cost}}
  - {id: similarity, type: seq.Align, params: {grid: [3, 3]}, inputs: {sequences: seqs}, outputs: {matrix: sim}}
  - {id: write_cost, type: io.WriteCsv, params: {path: cost.csv}, inputs: {in: cost}}
  - {id: write_similarity, type: io.WriteCsv, params: {path: similarity.csv}, inputs: {in: sim}}
