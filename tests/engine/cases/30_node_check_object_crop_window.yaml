graph: g
nodes:
  - {id: img, type: io.ReadWav, params: {path: x.wav}, outputs: {audio: a}}
  - id: crop
    type: vision.ObjectCrop
    params: {depth_units: grey, near_m: 1.5, far_m: 0.5}
    inputs: {image: rgb, depth: depth}
