graph: learn_pca_knn
description: >
  Chapter-4/5 recognition on small feature rows: PCA (90% of the variance) then
  3-NN on the projections, and sparse coding (2 bases) with 1-NN on the weights.
nodes:
  - {id: train, type: io.ReadCsv, params: {path: ../data/learn_train.csv}, outputs: {table: train}}
  - {id: labels, type: io.ReadCsv, params: {path: ../data/learn_labels.csv}, outputs: {table: labels}}
  - {id: queries, type: io.ReadCsv, params: {path: ../data/learn_queries.csv}, outputs: {table: queries}}
  - id: pca
    type: learn.Pca
    params: {variance_fraction: 0.9}
    inputs: {samples: train, queries: queries}
    outputs: {projected: train_pc, projected_queries: queries_pc}
  - {id: knn, type: learn.Knn, params: {k: 3}, inputs: {train: train_pc, train_labels: labels, queries: queries_pc}, outputs: {labels: knn}}
  - id: sparse
    type: learn.SparseCoding
    params: {bases: 2, gamma: 0.4, seed: 1}
    inputs: {train: train, train_labels: labels, queries: queries}
    outputs: {labels: sparse}
  - {id: write_knn, type: io.WriteCsv, params: {path: knn.csv}, inputs: {in: knn}}
  - {id: write_sparse, type: io.WriteCsv, params: {path: sparse.csv}, inputs: {in: sparse}}
