graph: quickstart
description: >
  The smallest complete graph: read a CSV of 2-D points (three blobs), find
  how many clusters there are with X-means, write the labels as CSV and a
  summary into results.json. Run it on your own data with
  `--set input=my.csv`. X-means starts from k_min centres and splits a
  cluster while the BIC (one variance shared by all clusters) improves; from
  a single centre, the first 2-way split of three blobs in a triangle merges
  two of them into one wide cluster and does not pay for itself, so we start
  from two.
params:
  input: data/three_blobs.csv
  k_min: 2
  k_max: 10
  seed: 1
nodes:
  - id: points
    type: io.ReadCsv
    params: {path: "${input}"}
    outputs: {table: points}
  - id: xmeans
    type: cluster.XMeans
    params: {k_min: "${k_min}", k_max: "${k_max}"}
    inputs: {points: points}
    outputs: {labels: labels}
  - id: labels_csv
    type: io.WriteCsv
    params: {path: labels.csv}
    inputs: {in: labels}
  - id: labels
    type: io.WriteJson
    inputs: {in: labels}
