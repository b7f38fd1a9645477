graph: consensus_csv
description: >
  Consensus (cluster.Consensus: CSPA, HGPA, MCLA, best ANMI) of several
  labellings given as a CSV with one labelling per column (items x
  labellings; a negative or empty cell = the item is missing from that
  labelling). Run it on your own with `--set input=my_labelings.csv`.
params:
  input: ../data/example_labelings.csv
  k_min: 2
  k_max: 4
nodes:
  - {id: labelings, type: io.ReadCsv, params: {path: "${input}"}, outputs: {table: labelings}}
  - id: consensus
    type: cluster.Consensus
    params: {k_min: "${k_min}", k_max: "${k_max}", methods: [cspa, hgpa, mcla]}
    inputs: {labelings: labelings}
    outputs: {labels: labels, anmi: anmi}
  - {id: labels_csv, type: io.WriteCsv, params: {path: consensus.csv}, inputs: {in: labels}}
  - {id: anmi_csv, type: io.WriteCsv, params: {path: anmi.csv}, inputs: {in: anmi}}
