graph: quickstart
description: >
  The smallest complete graph: read a CSV of 2-D points (three blobs), find
  how many clusters there are with X-means, write the labels as CSV and a
  summary into results.json. Run it on your own data with
  `--set input=my.csv`.
params:
  input: data/three_blobs.csv
  k_max: 10
  seed: 1
nodes:
  - id: points
    type: io.ReadCsv
    params: {path: "${input}"}
    outputs: {table: points}
  - id: xmeans
    type: cluster.XMeans
    params: {k_min: 1, k_max: "${k_max}"}
    inputs: {points: points}
    outputs: {labels: labels}
  - id: labels_csv
    type: io.WriteCsv
    params: {path: labels.csv}
    inputs: {in: labels}
  - id: labels
    type: io.WriteJson
    inputs: {in: labels}
