graph: ch5_experience
description: >
  Chapter 5's experience study (thesis §5.6) on the data a ch5_multimodal run saved
  (--set data=RUN_FOLDER): the information gain of the 12 behaviour-modality categorisations
  and of their consensus against N interactions per object (N drawn at random, `repeats` draws
  per N, mean and s.d.: Fig. 5.16/5.17), and the order dependence of the framework (the
  distributions of information gain over `order_repeats` shuffled orders of all the data, and
  how often the unified categorisation matched the one of the recorded order: Fig. 5.18). Each
  run takes sub-matrices of the saved similarity matrices -- the SOMs and alignments of the
  original run are reused, nothing is simulated or aligned again -- then normalised cut,
  occurrence, X-means and consensus as in ch5_multimodal.
params:
  data: runs/ch5      # output folder of a ch5_multimodal run, relative to where grounded runs
  seed: 0             # the run's seed: every draw of the repeats (= --seed S)
  behaviours: [drop_block, grasp_object, move_right, shake, flip, drop_object]
  per_object: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]   # N (capped at what the run recorded)
  repeats: 100        # random draws per N (thesis: 100)
  order_repeats: 100  # shuffled orders of all the data (thesis: 100)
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
  - id: truth
    type: io.ReadTruth
    params: {path: "${data}/data/truth.csv", relative_to: working_directory}
    outputs: {truth: truth}
  - id: run_unified
    type: io.ReadCsv
    params: {path: "${data}/data/unified.csv", relative_to: working_directory}
    outputs: {table: run_unified}

  - id: summary
    type: eval.Experience
    params: {per_object: "${per_object}", repeats: "${repeats}", order_repeats: "${order_repeats}",
             categories_min: "${categories_min}", categories_max: "${categories_max}"}
    inputs: {similarity: ["similarity.*"], truth: truth, reference: run_unified}
    outputs: {curve: experience_curve, order: order_dependence}
  - id: write_curve
    type: io.WriteCsv
    params: {path: experience.csv}
    inputs: {in: experience_curve}
  - id: write_order
    type: io.WriteCsv
    params: {path: order_dependence.csv}
    inputs: {in: order_dependence}
