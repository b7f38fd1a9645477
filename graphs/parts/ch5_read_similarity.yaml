# One behaviour-modality combination's all-pairs similarity matrix, as a ch5_multimodal run saved
# it (parts/ch5_categorise.yaml: RUN/data/similarity_<behaviour>_<modality>.grlog), for the
# follow-up graphs: they take sub-matrices of it instead of aligning again. `data` is the run's
# output folder, relative to where grounded was started. The stream is named
# similarity.<behaviour>/<modality>, which the follow-up nodes read as the combination's name.
params: {behaviour: drop_block, modality: audio, data: runs/ch5}
nodes:
  - id: read_similarity_${behaviour}_${modality}
    type: io.ReadSimilarity
    params: {path: "${data}/data/similarity_${behaviour}_${modality}.grlog", relative_to: working_directory}
    outputs: {similarity: "similarity.${behaviour}/${modality}"}
