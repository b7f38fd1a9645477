graph: g
nodes:
  - id: frames
    type: io.WriteImage
    params: {path: "{object}.jpg"}
    inputs: {in: rgb}
