graph: ch5_robustness
description: >
  Chapter 5's robustness checks (thesis §5.4.2) on the data a ch5_multimodal run saved
  (--set data=RUN_FOLDER): (a) a skewed object set -- every container and 4 random
  non-containers -- `repeats` times; (b) in every combination the data of one random container
  and one random non-container removed, `repeats` times; each repeat's unified categorisation
  compared with the one of all the data. (c) the 12 occurrence tables concatenated and
  clustered with X-means directly, as ch5_multimodal does (same node ids, so the same result).
  Runs take sub-matrices of the saved similarity matrices: nothing is simulated or aligned again.
params:
  data: runs/ch5      # output folder of a ch5_multimodal run, relative to where grounded runs
  seed: 0             # the run's seed: every draw of the repeats (= --seed S)
  behaviours: [drop_block, grasp_object, move_right, shake, flip, drop_object]
  repeats: 10         # repeats of checks a and b (thesis: 10)
  skewed_keep: 4      # check a: non-containers kept (thesis: 4 of 10)
  # X-means bounds on the categories of one combination. The lower bound is Weka's XMeans default
  # (-L 2): X-means' local BIC test cannot split a region made of two tight sub-clusters of two
  # outcome classes each (a split into halves that are themselves mixtures scores below the
  # parent), so from k = 1 it stopped at one category where four were plain (ch5 flip/audio at 3
  # trials). Objects whose occurrence vectors are all the same still form one category.
  categories_min: 2
  categories_max: 4   # X-means upper bound on categories per combination, as ch5_multimodal
nodes:
  - foreach: {behaviour: "${behaviours}", modality: [audio, vision]}
    include: parts/ch5_read_similarity.yaml
  - foreach: {behaviour: "${behaviours}", modality: [audio, vision]}
    nodes:
      - id: read_occurrence_${behaviour}_${modality}
        type: io.ReadCsv
        params: {path: "${data}/data/occurrence_${behaviour}_${modality}.csv", relative_to: working_directory}
        outputs: {table: "occurrence_${behaviour}_${modality}"}
  - id: truth
    type: io.ReadTruth
    params: {path: "${data}/data/truth.csv", relative_to: working_directory}
    outputs: {truth: truth}
  - id: run_unified
    type: io.ReadCsv
    params: {path: "${data}/data/unified.csv", relative_to: working_directory}
    outputs: {table: run_unified}

  # (c): as in ch5_multimodal.yaml
  - id: concatenate
    type: cluster.JoinColumns
    inputs: {in: ["occurrence_*"]}
    outputs: {out: joined_occurrences}
  - id: categorise_concatenated
    type: cluster.XMeans
    params: {k_min: "${categories_min}", k_max: "${categories_max}"}
    inputs: {points: joined_occurrences}
    outputs: {labels: concatenated.clusters}

  - id: summary
    type: eval.Robustness
    params: {repeats: "${repeats}", skewed_keep: "${skewed_keep}", categories_min: "${categories_min}", categories_max: "${categories_max}"}
    inputs: {similarity: ["similarity.*"], truth: truth, reference: run_unified, concatenated: concatenated.clusters}
    outputs: {runs: robustness_runs}
  - id: write_runs
    type: io.WriteCsv
    params: {path: robustness.csv}
    inputs: {in: robustness_runs}
