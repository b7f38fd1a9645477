// Payload types of the perception pipeline (audio, movement, state sequences;
// registered in data/signals_types_node.cc). Plain data, no engine code; the
// only engine header is the plain Metadata record, which data-set types keep
// per item so that a later node knows which interaction an item is.
//
// Per-interaction types (Audio, Spectrogram, Track, MovementSequence,
// StateSequence) say which interaction they are about in their packet's
// Metadata, not in the payload. Data-set types (SequenceSet,
// SimilarityMatrix) name their items, "<object>/<trial>" by default (see
// item_name()).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/metadata.h"

namespace grounded::data {

// "Audio": mono samples in [-1, 1) at sample_rate Hz.
struct Audio {
  double sample_rate = 0.0;
  std::vector<float> samples;
};

// "Spectrogram": bins × frames log power; column j is frame j (hop_s apart).
struct Spectrogram {
  Eigen::MatrixXd values;
  std::vector<double> bin_hz;  // centre frequency of each bin (size 0 or rows)
  double hop_s = 0.0;          // seconds between columns (0 = unknown)
};

// "Track": positions of tracked features; positions[f] is frames × dims
// ([x,y] or [x,y,z]) of feature names[f]; all features have the same frames.
struct Track {
  std::vector<std::string> names;
  std::vector<Eigen::MatrixXd> positions;
};

// "MovementSequence": rows are features (block, object, ...), columns frames,
// values 0 (still) or 1 (moving).
struct MovementSequence {
  std::vector<std::string> rows;
  Eigen::MatrixXd values;
};

// "StateSequence": one state (SOM node id or dependency-graph code) per frame.
struct StateSequence {
  std::vector<int> states;
};

// "SequenceSet": one state sequence per item of a data set.
struct SequenceSet {
  std::vector<std::string> items;
  std::vector<Metadata> meta;  // size 0 or items.size()
  std::vector<std::vector<int>> sequences;
};

// "SimilarityMatrix": n × n similarities (or costs, see `kind`) between items.
struct SimilarityMatrix {
  std::vector<std::string> items;
  std::vector<Metadata> meta;  // size 0 or items.size()
  Eigen::MatrixXd values;
  std::string kind = "similarity";  // "similarity" | "cost"
};

// "<object>/<trial>" of an interaction; "<object>" without a trial; otherwise
// "item<index>" (index = arrival order in the collecting node).
inline std::string item_name(const Metadata& meta, size_t index) {
  if (meta.object.empty()) return "item" + std::to_string(index);
  return meta.trial >= 0 ? meta.object + "/" + std::to_string(meta.trial) : meta.object;
}

// The object of an item name: "<object>" of "<object>/<trial>" (the last part all digits),
// otherwise the name itself ("red_bucket/flipped/3" -> "red_bucket/flipped").
inline std::string object_of(const std::string& item) {
  const auto cut = item.rfind('/');
  if (cut == std::string::npos || cut + 1 == item.size()) return item;
  for (size_t i = cut + 1; i < item.size(); ++i)
    if (item[i] < '0' || item[i] > '9') return item;
  return item.substr(0, cut);
}

}  // namespace grounded::data
