graph: g
nodes:
  - id: t
    type: test.TruthSource
    outputs: {truth: labels}
  - id: s
    type: eval.TestTruthSink
    inputs: {truth: labels}
  - id: c
    type: test.Counter
    outputs: {out: x}
  - id: e
    type: eval.TestTruthSink
    inputs: {truth: x}
