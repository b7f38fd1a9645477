graph: movement_push
description: >
  Chapter-4 push outcome: a block/object track CSV (columns block_x, block_y,
  object_x, object_y in pixels) -> movement detection -> co-movement features
  f1, f2 as CSV, the movement sequence in results.json.
nodes:
  - {id: read, type: io.ReadCsv, params: {path: ../data/track_push.csv}, outputs: {table: track}}
  - {id: detect, type: movement.Detect, params: {delta: 10, width: 5}, inputs: {track: track}, outputs: {movement: moving}}
  - {id: co, type: movement.CoMovement, params: {delta: 10, width: 5}, inputs: {track: track}, outputs: {features: features}}
  - {id: moving_json, type: io.WriteJson, inputs: {in: moving}}
  - {id: write, type: io.WriteCsv, params: {path: co_movement.csv}, inputs: {in: features}}
