# Chapter 5 vision front end for one behaviour: block and object tracked by colour in the ZCam's
# colour frames ([x, y] only), movement when displaced > delta px over two frames, box filter of
# width 3 -> movement sequence, columns in {0,1}^2 (thesis §5.3.3).
params: {behaviour: drop_block, delta: 2.5, width: 3}
nodes:
  - id: track_${behaviour}
    type: vision.ColorBlobTracker
    params: {features: [{name: block}, {name: object}]}
    inputs:
      image: {stream: rgb, where: {behaviour: "${behaviour}"}}
      colours: {stream: colours, where: {behaviour: "${behaviour}"}}
    outputs: {track: "track_${behaviour}"}
  - id: movement_${behaviour}
    type: movement.Detect
    params: {delta: "${delta}", width: "${width}"}
    inputs: {track: "track_${behaviour}"}
    outputs: {movement: "columns_${behaviour}_vision"}
