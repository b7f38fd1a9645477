graph: audio_som_align
description: >
  Chapter-5 audio path on four short recordings (graphs/data/audio/<object>_<trial>.wav):
  33-bin spectrogram -> 2x2 SOM trained on all columns -> state sequences ->
  all-pairs Needleman-Wunsch similarity, written as CSV.
nodes:
  - id: wav
    type: io.ReadWav
    params: {paths: [../data/audio/cup_0.wav, ../data/audio/cup_1.wav, ../data/audio/box_0.wav, ../data/audio/box_1.wav], behaviour: drop_block}
    outputs: {audio: audio}
  - {id: spectrogram, type: audio.Spectrogram, inputs: {audio: audio}, outputs: {spectrogram: spec}}
  - id: som
    type: seq.SomTrain
    params: {rows: 2, cols: 2, sample_fraction: 0.5, seed: 1, save: som.txt}
    inputs: {columns: spec}
    outputs: {model: model}
  - {id: map, type: seq.SomMap, inputs: {columns: spec, model: model}, outputs: {sequences: states}}
  - {id: align, type: seq.Align, params: {gap: 1.0}, inputs: {sequences: states, model: model}, outputs: {matrix: similarity}}
  - {id: states_json, type: io.WriteJson, inputs: {in: states}}
  - {id: write, type: io.WriteCsv, params: {path: similarity.csv}, inputs: {in: similarity}}
