graph: g
nodes:
  - id: t
    type: test.TruthSource
    outputs: {truth: labels}
  - id: learner
    type: test.TruthReader
    inputs: {truth: labels}
