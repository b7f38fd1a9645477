graph: ch6_dependency
description: >
  Chapter 6 (thesis §6): each of 20 objects with each of 5 blocks; the hand, the block and the
  object are tracked by colour in the head camera's 15 fps film of the whole trial, with dense
  optical flow suppressing vacillation and capping each step; movement > 5 px, box filter 5;
  windowed G-tests (45 frames) give a dependency graph per window, the trial a string of
  3-bit codes; edit distances -> normalised cut outcome classes -> occurrence per object ->
  X-means categories.
params:
  objects: []       # a subset of the object set for a quick run; [] = all of them
  behaviour_params: []  # behaviour options other than the defaults, e.g. [shake.duration_s=3] (docs/hal.md)
  grasp_assist: protocol  # the sim's grasp assist: protocol (its setting: on), on or off
  blocks: []        # a subset of the five blocks; [] = all of them
  trials: 1          # trials per object and block (thesis: 1, i.e. 5 per object)
  seed: 0           # the run's seed: the experimenter's placements, the looks, every draw (= --seed S)
  flow: farneback    # the flow cap's dense flow; dis: the run in a third of the time, a little worse (docs/reproducing.md)
  window: 45
  alpha: 0.05
hal: {binding: sim}
nodes:
  - id: session
    type: hal.Session
    params: {protocol: ch6, trials: "${trials}", objects: "${objects}", blocks: "${blocks}", behaviour_params: "${behaviour_params}",
             grasp_assist: "${grasp_assist}"}
    outputs: {camera: camera, colours: colours, truth: truth, report: session, interaction_truth: interactions, commands: commands}
  - id: track
    type: vision.ColorBlobTracker
    params: {features: [{name: hand}, {name: block}, {name: object}]}
    inputs: {image: camera, colours: colours}
    outputs: {frames: tracked_frames}
  - id: flow_cap
    type: vision.FlowCap
    params: {method: "${flow}", roi_margin: 64}   # flow only around the hand, block and object: the same cap, far cheaper
    inputs: {image: camera, frames: tracked_frames}
    outputs: {track: track}
  - id: movement
    type: movement.Detect
    params: {delta: 5, width: 5}
    inputs: {track: track}
    outputs: {movement: movement}
  - id: graphs
    type: movement.DependencyGraphs
    params: {window: "${window}", alpha: "${alpha}"}
    inputs: {movement: movement}
    outputs: {counts: edge_counts, sequences: strings}
  - id: distances
    type: seq.Align
    params: {method: levenshtein}
    inputs: {sequences: strings}
    outputs: {similarity: similarity}
  - id: outcomes
    type: cluster.NormalizedCut
    params: {alpha: 0.995, beta: 0.4}
    inputs: {similarity: similarity}
    outputs: {labels: outcome_classes}
  - id: occurrence
    type: cluster.Occurrence
    inputs: {outcomes: outcome_classes}
    outputs: {occurrence: occurrence}
  - id: categorise
    type: cluster.XMeans
    params: {k_min: 2, k_max: 4}   # k_min: Weka XMeans' default (see ch5_multimodal.yaml)
    inputs: {points: occurrence}
    outputs: {labels: categories}
  - id: evaluate
    type: eval.InformationGain
    inputs: {labels: categories, truth: truth}
    outputs: {scores: scores, misclassified: misclassified}
  - id: summary
    type: eval.Summary
    inputs: {in: [categories, misclassified, scores, outcome_classes, session, interactions]}
  - {id: write_occurrence, type: io.WriteCsv, params: {path: occurrence.csv}, inputs: {in: occurrence}}
  # for the figures (scripts/figures): the edge count of every window of every trial (Fig. 6.6), the categories (Fig. 6.7)
  - {id: write_edge_counts, type: io.AppendCsv, params: {path: dependency_edges.csv}, inputs: {in: edge_counts}}
  - {id: write_categories, type: io.WriteCsv, params: {path: categories.csv}, inputs: {in: categories}}
  # per interaction, whether the block was inside the object (ground truth: an eval node writes it, nothing reads it back)
  - {id: write_interaction_truth, type: eval.WriteTruth, params: {path: interaction_truth.csv}, inputs: {truth: interactions}}
