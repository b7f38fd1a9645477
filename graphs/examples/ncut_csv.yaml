graph: ncut_csv
description: >
  Recursive normalised cut (cluster.NormalizedCut) of a square similarity
  matrix from a CSV (header row of item names, first column item names).
  Run it on your own matrix with `--set input=my_similarity.csv`.
params:
  input: ../data/example_similarity.csv
  alpha: 0.995
  beta: 0.40
nodes:
  - {id: similarity, type: io.ReadCsv, params: {path: "${input}"}, outputs: {table: similarity}}
  - id: ncut
    type: cluster.NormalizedCut
    params: {alpha: "${alpha}", beta: "${beta}"}
    inputs: {similarity: similarity}
    outputs: {labels: labels, tree: tree}
  - {id: labels_csv, type: io.WriteCsv, params: {path: labels.csv}, inputs: {in: labels}}
  - {id: tree, type: io.WriteJson, inputs: {in: tree}}
