graph: g
nodes:
  # a param that fails its declared kind is reported once: the node's own check does not run
  - id: a
    type: test.Vocabulary
    params: {words: 3}
  - id: b
    type: test.Vocabulary
    params: {words: [one, throw]}
