graph: g
nodes:
  - id: track
    type: vision.ColorBlobTracker
    params:
      features: [{name: block, h: [0, 300]}]
    inputs: {image: rgb}
