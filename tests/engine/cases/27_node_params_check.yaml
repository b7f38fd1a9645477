# set: words=[one, tow]
graph: g
params: {words: [one]}
nodes:
  - id: a
    type: test.Vocabulary
    params:
      words: "${words}"
      file: no_such_file.csv
