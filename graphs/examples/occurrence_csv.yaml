graph: occurrence_csv
description: >
  Chapter-4 style categorisation from interaction outcomes: a CSV of
  item,label where each item is one interaction named <object>/<trial> and the
  label its outcome class; cluster.Occurrence counts each object's outcome
  classes, cluster.ZScore normalises each class across objects, and
  cluster.XMeans groups the objects. `--set input=my_outcomes.csv`.
params:
  input: ../data/example_outcomes.csv
  norm: counts
nodes:
  - {id: outcomes, type: io.ReadCsv, params: {path: "${input}"}, outputs: {table: outcomes}}
  - id: occurrence
    type: cluster.Occurrence
    params: {norm: "${norm}"}
    inputs: {outcomes: outcomes}
    outputs: {occurrence: counts}
  - {id: zscore, type: cluster.ZScore, inputs: {in: counts}, outputs: {out: z}}
  - {id: xmeans, type: cluster.XMeans, params: {k_min: 1, k_max: 4}, inputs: {points: z}, outputs: {labels: labels}}
  - {id: occurrence_csv, type: io.WriteCsv, params: {path: occurrence.csv}, inputs: {in: counts}}
  - {id: labels_csv, type: io.WriteCsv, params: {path: labels.csv}, inputs: {in: labels}}
