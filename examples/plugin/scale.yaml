graph: plugin_example
description: Reads a CSV, scales it with the plugin's node, stores it in results.json.
params: {factor: 10}
nodes:
  - id: read
    type: io.ReadCsv
    params: {path: ../../graphs/data/three_blobs.csv}
    outputs: {table: points}
  - id: scale
    type: example.Scale
    params: {factor: "${factor}"}
    inputs: {in: points}
    outputs: {out: scaled}
  - id: scaled
    type: io.WriteJson
    inputs: {in: scaled}
