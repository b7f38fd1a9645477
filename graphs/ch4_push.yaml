graph: ch4_push
description: >
  Chapter 4 (thesis §4): the robot drops a block near each of 10 objects (5 containers, the
  same 5 flipped over) and pushes the object 10 cm; the block and the object are tracked by
  colour in the RGB-D frames of the push; co-movement features -> X-means outcome classes ->
  per-object outcome counts, z-scored -> X-means categories; a sparse-coding visual model of
  one depth view per object categorises the 20 novel objects by sight alone.
params:
  objects: []       # a subset of the object set for a quick run; [] = all of them
  behaviour_params: []  # behaviour options other than the defaults, e.g. [shake.duration_s=3] (docs/hal.md)
  grasp_assist: protocol  # the sim's grasp assist: protocol (its setting: on), on or off
  trials: 100        # pushes per object (thesis: 100)
  seed: 0           # the run's seed: the experimenter's placements, the looks, every draw (= --seed S)
  # px: moving when displaced more than this between two consecutive frames. The thesis's 10 px
  # belongs to its ZCam placement; the simulated ZCam sees 10 cm of push as ~35 px, and a push of
  # 16 cm/s moves the object ~3-4 px a frame, so 10 px would never see it move: scaled to 3.
  delta: 3
  width: 5           # box filter width (frames)
  # 2-means runs per split test of the outcome classes' X-means (cluster.XMeans split_tries). One
  # (the paper's) can stop at one class on these long-tailed pushes: at seed 2 it did, and every
  # object then had the same history. Five: 6 classes there, and at seeds 0 and 1 the same
  # categories as one (docs/reproducing.md, "Other seeds and settings").
  outcome_split_tries: 5
hal: {binding: sim}
nodes:
  - id: session
    type: hal.Session
    params: {protocol: ch4, trials: "${trials}", objects: "${objects}", behaviour_params: "${behaviour_params}",
             grasp_assist: "${grasp_assist}"}
    outputs: {rgb: rgb, depth: depth, colours: colours, background: background, truth: truth, report: session, interaction_truth: interactions, commands: commands}

  # --- what happened: outcome classes of the pushes -----------------------------------------
  - id: track
    type: vision.ColorBlobTracker
    params: {features: [{name: block}, {name: object}]}
    inputs:
      image: {stream: rgb, where: {behaviour: push}}
      depth: {stream: depth, where: {behaviour: push}}
      colours: {stream: colours, where: {behaviour: push}}
    outputs: {track: track}
  - id: co_movement
    type: movement.CoMovement
    params: {delta: "${delta}", width: "${width}"}
    inputs: {track: track}
    outputs: {features: features}
  - id: outcomes
    type: cluster.XMeans
    params: {k_min: 1, k_max: 6, split_tries: "${outcome_split_tries}"}
    inputs: {points: features}
    outputs: {labels: outcome_classes}
  - id: history
    type: cluster.Occurrence
    params: {norm: counts}
    inputs: {outcomes: outcome_classes}
    outputs: {occurrence: history}
  - id: zscore
    type: cluster.ZScore
    inputs: {in: history}
    outputs: {out: history_z}
  - id: categorise
    type: cluster.XMeans
    params: {k_min: 2, k_max: 3}   # k_min: Weka XMeans' default (see ch5_multimodal.yaml)
    inputs: {points: history_z}
    outputs: {labels: categories}
  - id: evaluate
    type: eval.InformationGain
    inputs: {labels: categories, truth: truth}
    outputs: {scores: scores, misclassified: misclassified}

  # --- what it looks like: one depth view per object, sparse coding, 1-NN -------------------
  - id: crop
    type: vision.ObjectCrop
    # the ZCam's 8-bit depth image, as the thesis's inputs (Fig. 4.4).
    # Its missing readings are black (0) in that image, as beyond the window: not filled.
    params: {emit: first, depth_units: grey, fill_missing: false}
    inputs:
      image: {stream: rgb, where: {behaviour: look}}
      depth: {stream: depth, where: {behaviour: look}}
      background: background
    outputs: {crop: views, colour_crop: thumbnails}
  - id: novel_session
    type: hal.Session
    params: {protocol: ch4_novel}
    outputs: {rgb: novel_rgb, depth: novel_depth, background: novel_background, truth: novel_truth, commands: novel_commands}
  - id: novel_crop
    type: vision.ObjectCrop
    # the ZCam's 8-bit depth image, as the thesis's inputs (Fig. 4.4).
    # Its missing readings are black (0) in that image, as beyond the window: not filled.
    params: {emit: first, depth_units: grey, fill_missing: false}
    inputs: {image: novel_rgb, depth: novel_depth, background: novel_background}
    outputs: {crop: novel_views}
  - id: visual_model
    type: learn.SparseCoding
    # skip: an object whose every trial was skipped (its grasps failed) has a view but no category.
    # data_sd: gamma 0.4 (Lee et al.'s) is for rows of unit s.d.; on 8-bit depth it would be no
    # penalty, and the two bases any rotation of one subspace, as the initial bases' seed falls.
    params: {bases: 2, gamma_scale: data_sd, unlabelled: skip}
    inputs: {train: views, train_labels: categories, queries: novel_views}
    outputs: {labels: novel_predicted}
  - id: novel
    type: eval.NovelAccuracy
    inputs: {predicted: novel_predicted, truth: novel_truth, categories: categories, train_truth: truth}
    outputs: {scores: novel, misclassified: novel.misclassified}

  - id: summary
    type: eval.Summary
    inputs: {in: [outcome_classes, categories, misclassified, novel, novel.misclassified, scores, session, interactions]}
  - {id: write_features, type: io.WriteCsv, params: {path: co_movement.csv}, inputs: {in: features}}
  - {id: write_history, type: io.WriteCsv, params: {path: outcome_counts.csv}, inputs: {in: history}}
  # for the figures (scripts/figures): the categories and one colour thumbnail per object
  - {id: write_categories, type: io.WriteCsv, params: {path: categories.csv}, inputs: {in: categories}}
  # per interaction, whether the block was inside the object (ground truth: an eval node writes it, nothing reads it back)
  - {id: write_interaction_truth, type: eval.WriteTruth, params: {path: interaction_truth.csv}, inputs: {truth: interactions}}
  - {id: write_thumbnails, type: io.WriteImage, params: {path: "thumbnails/{object}.png", once_per: object}, inputs: {in: thumbnails}}
