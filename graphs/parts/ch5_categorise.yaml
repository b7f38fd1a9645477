# Chapter 5's categorisation of one behaviour-modality combination (thesis §5.3.4-5.3.6):
# SOM trained on 5% of the columns -> state sequences -> all-pairs Needleman-Wunsch ->
# recursive normalised cut (alpha 0.995, beta 0.4) = outcome classes -> occurrence vector per
# object -> X-means = the categorisation; information gain against the human labels with a
# 100-shuffle baseline. Stream names place the figures in the run's summary (eval.Summary).
params: {behaviour: drop_block, modality: audio, som_rows: 6, som_cols: 6, categories_min: 2, categories_max: 4}
nodes:
  - id: som_${behaviour}_${modality}
    type: seq.SomTrain
    params: {rows: "${som_rows}", cols: "${som_cols}", sample_fraction: 0.05}
    inputs: {columns: "columns_${behaviour}_${modality}"}
    outputs: {model: "som_${behaviour}_${modality}"}
  - id: states_${behaviour}_${modality}
    type: seq.SomMap
    inputs: {columns: "columns_${behaviour}_${modality}", model: "som_${behaviour}_${modality}"}
    outputs: {sequences: "states_${behaviour}_${modality}"}
  - id: align_${behaviour}_${modality}
    type: seq.Align
    inputs: {sequences: "states_${behaviour}_${modality}", model: "som_${behaviour}_${modality}"}
    outputs: {similarity: "similarity_${behaviour}_${modality}"}
  - id: outcomes_${behaviour}_${modality}
    type: cluster.NormalizedCut
    params: {alpha: 0.995, beta: 0.4}
    inputs: {similarity: "similarity_${behaviour}_${modality}"}
    outputs: {labels: "outcomes_${behaviour}_${modality}"}
  - id: occurrence_${behaviour}_${modality}
    type: cluster.Occurrence
    inputs: {outcomes: "outcomes_${behaviour}_${modality}"}
    outputs: {occurrence: "occurrence_${behaviour}_${modality}"}
  - id: categorise_${behaviour}_${modality}
    type: cluster.XMeans
    params: {k_min: "${categories_min}", k_max: "${categories_max}"}
    inputs: {points: "occurrence_${behaviour}_${modality}"}
    outputs: {labels: "combinations.${behaviour}/${modality}.clusters"}
  - id: evaluate_${behaviour}_${modality}
    type: eval.InformationGain
    inputs: {labels: "combinations.${behaviour}/${modality}.clusters", truth: truth}
    outputs: {scores: "combinations.${behaviour}/${modality}.scores",
              misclassified: "combinations.${behaviour}/${modality}.misclassified"}

  # Saved into the run's data/ folder for the follow-up graphs (ch5_experience, ch5_robustness),
  # which read them instead of simulating and aligning again.
  - id: save_similarity_${behaviour}_${modality}
    type: io.WriteData
    params: {path: "data/similarity_${behaviour}_${modality}.grlog"}
    inputs: {in: ["similarity_${behaviour}_${modality}"]}
  - id: save_occurrence_${behaviour}_${modality}
    type: io.WriteCsv
    params: {path: "data/occurrence_${behaviour}_${modality}.csv"}
    inputs: {in: "occurrence_${behaviour}_${modality}"}
