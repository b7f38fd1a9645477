nodes:
  - id: a
    type: test.Counter
