graph: evaluate_csv
description: >
  Scores a clustering (CSV item,label, e.g. labels.csv written by another
  graph) against human labels (CSV item,class, read by io.ReadTruth):
  information gain with a label-shuffle baseline, the misclassified items,
  and NMI. Results go to results.json. `--set labels=my.csv --set truth=mine.csv`.
params:
  labels: ../data/example_labels.csv
  truth: ../data/example_truth.csv
  shuffles: 100
nodes:
  - {id: labels, type: io.ReadCsv, params: {path: "${labels}"}, outputs: {table: labels}}
  - {id: truth, type: io.ReadTruth, params: {path: "${truth}"}, outputs: {truth: truth}}
  - id: information_gain
    type: eval.InformationGain
    params: {shuffles: "${shuffles}"}
    inputs: {labels: labels, truth: truth}
    outputs: {scores: scores, misclassified: misclassified}
  - {id: nmi, type: eval.Nmi, inputs: {labels: labels, reference: truth}, outputs: {scores: nmi_scores}}
  - {id: misclassified_csv, type: io.WriteCsv, params: {path: misclassified.csv}, inputs: {in: misclassified}}
