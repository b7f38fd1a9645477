graph: ch5_multimodal
description: >
  Chapter 5 (thesis §5): six behaviours (drop block, grasp, move right, shake, flip, drop
  object) on 20 objects (10 containers and the same 10 flipped), heard and seen: 12
  behaviour-modality categorisations (SOM -> Needleman-Wunsch -> normalised cut -> occurrence
  -> X-means), each scored by information gain against a shuffle baseline; their consensus
  (CSPA/HGPA/MCLA, p = 2..10) is the unified categorisation; a PCA + 3-NN model of one depth
  view per object categorises the 30 novel objects by sight.
params:
  objects: []       # a subset of the object set for a quick run; [] = all of them
  behaviour_params: []  # behaviour options other than the defaults, e.g. [shake.duration_s=3] (docs/hal.md)
  grasp_assist: protocol  # the sim's grasp assist: protocol (its setting: on), on or off
  trials: 100      # interactions per object and behaviour (thesis: 100)
  seed: 0           # the run's seed: the experimenter's placements, the looks, every draw (= --seed S)
  behaviours: [drop_block, grasp_object, move_right, shake, flip, drop_object]
  som_rows: 6
  som_cols: 6
  # X-means bounds on the categories of one combination. The lower bound is Weka's XMeans default
  # (-L 2): X-means' local BIC test cannot split a region made of two tight sub-clusters of two
  # outcome classes each (a split into halves that are themselves mixtures scores below the
  # parent), so from k = 1 it stopped at one category where four were plain (ch5 flip/audio at 3
  # trials). Objects whose occurrence vectors are all the same still form one category.
  categories_min: 2
  categories_max: 4   # X-means upper bound on categories per combination
hal: {binding: sim}
nodes:
  - id: session
    type: hal.Session
    params: {protocol: ch5, trials: "${trials}", objects: "${objects}", behaviour_params: "${behaviour_params}",
             grasp_assist: "${grasp_assist}"}
    outputs: {rgb: rgb, depth: depth, audio: audio, colours: colours, background: background, truth: truth, report: session, interaction_truth: interactions, commands: commands}

  - foreach: {behaviour: "${behaviours}"}
    include: parts/ch5_audio_features.yaml
  - foreach: {behaviour: "${behaviours}"}
    include: parts/ch5_vision_features.yaml
  - foreach: {behaviour: "${behaviours}", modality: [audio, vision]}
    include: parts/ch5_categorise.yaml

  # --- unification: consensus of the 12 categorisations ------------------------------------
  - id: consensus
    type: cluster.Consensus
    params: {k_min: 2, k_max: 10}
    inputs: {labelings: ["combinations.*.clusters"]}
    outputs: {labels: unified.k, method: unified.method}
  - id: evaluate_unified
    type: eval.InformationGain
    inputs: {labels: unified.k, truth: truth}
    outputs: {scores: unified.scores, misclassified: unified.misclassified}

  # --- robustness (c), thesis §5.4.2: the 12 occurrence vectors concatenated, X-means directly
  - id: concatenate
    type: cluster.JoinColumns
    inputs: {in: ["occurrence_*"]}
    outputs: {out: joined_occurrences}
  - id: categorise_concatenated
    type: cluster.XMeans
    params: {k_min: "${categories_min}", k_max: "${categories_max}"}
    inputs: {points: joined_occurrences}
    outputs: {labels: concatenated.clusters}
  - id: evaluate_concatenated
    type: eval.InformationGain
    inputs: {labels: concatenated.clusters, truth: truth}
    outputs: {scores: concatenated.scores, misclassified: concatenated.misclassified}

  # --- the visual model: PCA of one depth crop per object, 3-NN, 30 novel objects ----------
  - id: crop
    type: vision.ObjectCrop
    params: {emit: first}
    inputs:
      image: {stream: rgb, where: {behaviour: look}}
      depth: {stream: depth, where: {behaviour: look}}
      background: background
    outputs: {crop: views, colour_crop: thumbnails}
  - id: novel_session
    type: hal.Session
    params: {protocol: ch5_novel}
    outputs: {rgb: novel_rgb, depth: novel_depth, background: novel_background, truth: novel_truth, commands: novel_commands}
  - id: novel_crop
    type: vision.ObjectCrop
    params: {emit: first}
    inputs: {image: novel_rgb, depth: novel_depth, background: novel_background}
    outputs: {crop: novel_views}
  - id: pca
    type: learn.Pca
    params: {variance_fraction: 0.9}   # thesis: the first 5 components held ~90%
    inputs: {samples: views, queries: novel_views}
    outputs: {projected: views_pca, projected_queries: novel_views_pca}
  - id: visual_model
    type: learn.Knn
    # ties to the nearest: the unified categories are numbers without an order, and with three
    # neighbours in three categories the smallest number would win (nodes/learn/knn.h)
    # skip: an object whose every trial was skipped (its grasps failed) has a view but no category
    # fewer_rows: all: a quick run on two objects has two training views for the three neighbours
    params: {k: 3, ties: nearest, unlabelled: skip, fewer_rows: all}
    inputs: {train: views_pca, train_labels: unified.k, queries: novel_views_pca}
    outputs: {labels: novel_predicted}
  - id: novel
    type: eval.NovelAccuracy
    inputs: {predicted: novel_predicted, truth: novel_truth, categories: unified.k, train_truth: truth}
    outputs: {scores: novel, misclassified: novel.misclassified}

  # --- saved for the follow-up graphs (ch5_experience, ch5_robustness: --set data=THIS_RUN) --
  # beside each combination's similarity matrix and occurrence table (parts/ch5_categorise.yaml)
  - id: save_truth
    type: eval.WriteTruth
    params: {path: data/truth.csv}
    inputs: {truth: truth}
  - id: save_unified
    type: io.WriteCsv
    params: {path: data/unified.csv}
    inputs: {in: unified.k}

  - id: summary
    type: eval.Summary
    inputs: {in: ["combinations.*", "unified.*", "concatenated.*", novel, novel.misclassified, session, interactions]}

  # --- for the figures (scripts/figures): each categorisation, the unified one, a thumbnail per object
  - foreach: {behaviour: "${behaviours}", modality: [audio, vision]}
    nodes:
      - {id: "write_clusters_${behaviour}_${modality}", type: io.WriteCsv,
         params: {path: "categorisations/${behaviour}_${modality}.csv"}, inputs: {in: "combinations.${behaviour}/${modality}.clusters"}}
  - {id: write_unified, type: io.WriteCsv, params: {path: unified_categories.csv}, inputs: {in: unified.k}}
  - {id: write_thumbnails, type: io.WriteImage, params: {path: "thumbnails/{object}.png", once_per: object}, inputs: {in: thumbnails}}
