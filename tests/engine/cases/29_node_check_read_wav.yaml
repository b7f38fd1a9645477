graph: g
nodes:
  - id: wav
    type: io.ReadWav
    params: {paths: [no_such_take.wav]}
    outputs: {audio: a}
  - id: none
    type: io.ReadWav
    outputs: {audio: b}
