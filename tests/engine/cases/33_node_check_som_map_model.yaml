graph: g
nodes:
  - {id: train, type: seq.SomTrain, inputs: {columns: cols}, outputs: {model: model}}
  - id: both
    type: seq.SomMap
    params: {model_path: som.txt}
    inputs: {columns: cols, model: model}
  - id: neither
    type: seq.SomMap
    inputs: {columns: cols}
  - id: missing
    type: seq.SomMap
    params: {model_path: no_such_som.txt}
    inputs: {columns: cols}
