// Small helpers shared by the perception node adapters (audio, sequence,
// movement, learn). Engine-facing: include only from *_node.cc files.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/node.h"

namespace grounded::data {

// Runs body(); an algorithm's std::invalid_argument becomes a node error that
// names `what` (e.g. the item) before the algorithm's own message.
template <class Body>
Status guarded(const Context& ctx, const std::string& what, Body&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    return node_error(ctx, what.empty() ? std::string(e.what()) : what + ": " + e.what());
  }
}

// The `seed` parameter: -1 (the default) derives it from the graph seed and
// the node id, so a graph's --seed reaches every node.
inline uint64_t seed_param(const Context& ctx) {
  const int64_t seed = ctx.param<int64_t>("seed");
  return seed >= 0 ? uint64_t(seed) : ctx.seed();
}

}  // namespace grounded::data

#include <optional>

#include "nodes/data/signals.h"
#include "nodes/data/table.h"

namespace grounded::data {

// The observation columns (dim × n) of a packet for the SOM: a Spectrogram
// or a MovementSequence as it is (one column per frame), a Matrix transposed
// (its rows are the observations). Empty optional for any other type.
inline std::optional<Eigen::MatrixXd> observation_columns(const Packet& p) {
  if (p.holds<Spectrogram>()) return p.get<Spectrogram>().values;
  if (p.holds<MovementSequence>()) return p.get<MovementSequence>().values;
  if (p.holds<Table>()) return Eigen::MatrixXd(p.get<Table>().values.transpose());
  return std::nullopt;
}

inline std::string columns_types_hint(const Packet& p) {
  return "expects a Spectrogram, MovementSequence or Matrix, got " + p.type().name;
}

}  // namespace grounded::data

namespace grounded::data {

// A Track from a Track packet or from a Matrix (e.g. io.ReadCsv of a track
// file): columns named "<feature>_<axis>" (block_x, block_y, object_x, ...)
// are grouped by feature in order of first appearance; an unnamed Matrix is
// one feature, "feature". Empty optional for any other type.
inline std::optional<Track> track_of(const Packet& p) {
  if (p.holds<Track>()) return p.get<Track>();
  if (!p.holds<Table>()) return std::nullopt;
  const Table& t = p.get<Table>();
  Track track;
  if (t.columns.empty()) {
    track.names = {"feature"};
    track.positions = {t.values};
    return track;
  }
  std::vector<std::vector<Eigen::Index>> columns;
  for (Eigen::Index c = 0; c < t.values.cols(); ++c) {
    const std::string& name = t.columns[size_t(c)];
    const auto cut = name.rfind('_');
    const std::string feature = cut == std::string::npos ? name : name.substr(0, cut);
    const auto it = std::find(track.names.begin(), track.names.end(), feature);
    if (it == track.names.end()) {
      track.names.push_back(feature);
      columns.push_back({c});
    } else {
      columns[size_t(it - track.names.begin())].push_back(c);
    }
  }
  for (const auto& cols : columns) {
    Eigen::MatrixXd m(t.values.rows(), Eigen::Index(cols.size()));
    for (size_t k = 0; k < cols.size(); ++k) m.col(Eigen::Index(k)) = t.values.col(cols[k]);
    track.positions.push_back(std::move(m));
  }
  return track;
}

}  // namespace grounded::data

namespace grounded::data {

// Rows of several Matrix packets stacked in arrival order (a data-set node
// buffering per-interaction feature rows). Row names: the table's own, else
// the packet's item name (with "#k" for the k-th row of a multi-row packet).
class RowBuffer {
 public:
  // An error message (empty on success) when the column count differs.
  std::string add(const Packet& p) {
    const Table& t = p.get<Table>();
    if (rows_ > 0 && t.values.cols() != values_.cols())
      return "a packet has " + std::to_string(t.values.cols()) + " columns, earlier ones " +
             std::to_string(values_.cols());
    if (rows_ == 0) {
      columns_ = t.columns;
      values_.resize(0, t.values.cols());
    }
    Eigen::MatrixXd grown(rows_ + t.values.rows(), t.values.cols());
    grown.topRows(rows_) = values_.topRows(rows_);
    grown.bottomRows(t.values.rows()) = t.values;
    values_ = std::move(grown);
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
      if (!t.rows.empty()) {
        names_.push_back(t.rows[size_t(r)]);
      } else {
        const std::string item = item_name(p.meta(), packets_);
        names_.push_back(t.values.rows() == 1 ? item : item + "#" + std::to_string(r));
      }
    }
    rows_ += t.values.rows();
    ++packets_;
    return {};
  }

  bool empty() const { return rows_ == 0; }
  const Eigen::MatrixXd& values() const { return values_; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  Eigen::MatrixXd values_;
  std::vector<std::string> names_, columns_;
  Eigen::Index rows_ = 0;
  size_t packets_ = 0;
};

}  // namespace grounded::data

namespace grounded::data {

// Training labels collected from Labels packets or one-column Matrix packets
// (integers, e.g. io.ReadCsv), matched to training rows by item name when
// both are named, else by position.
class LabelBuffer {
 public:
  std::string add(const Packet& p) {
    if (p.holds<Labels>()) {
      const Labels& l = p.get<Labels>();
      for (size_t i = 0; i < l.labels.size(); ++i) {
        items_.push_back(l.items.empty() ? std::string() : l.items[i]);
        labels_.push_back(l.labels[i]);
      }
      return {};
    }
    if (!p.holds<Table>()) return "expects Labels or a one-column Matrix, got " + p.type().name;
    const Table& t = p.get<Table>();
    if (t.values.cols() != 1) return "a label Matrix needs one column, got " + std::to_string(t.values.cols());
    for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
      const double v = t.values(r, 0);
      if (v != std::floor(v) || std::abs(v) > 1e9)
        return "label at row " + std::to_string(r) + " is not an integer: " + std::to_string(v);
      items_.push_back(t.rows.empty() ? std::string() : t.rows[size_t(r)]);
      labels_.push_back(int(v));
    }
    return {};
  }

  // Whether labels are matched to rows by item name (every label names its item).
  bool named() const {
    return !items_.empty() && std::all_of(items_.begin(), items_.end(), [](const auto& s) { return !s.empty(); });
  }

  // The label of a named row (its item's, or its object's for a view of a labelled object);
  // nullopt when there is none. Only for named() labels.
  std::optional<int> find(const std::string& name) const {
    auto it = std::find(items_.begin(), items_.end(), name);
    if (it == items_.end()) it = std::find(items_.begin(), items_.end(), object_of(name));
    if (it == items_.end()) return std::nullopt;
    return labels_[size_t(it - items_.begin())];
  }

  // One label per name; throws std::invalid_argument naming the mismatch.
  std::vector<int> for_rows(const std::vector<std::string>& names) const {
    if (named()) {
      std::vector<int> out;
      for (const auto& n : names) {
        const auto label = find(n);
        if (!label) throw std::invalid_argument("labels: no label for training row '" + n + "'");
        out.push_back(*label);
      }
      return out;
    }
    if (labels_.size() != names.size())
      throw std::invalid_argument("labels: " + std::to_string(labels_.size()) + " labels for " +
                                  std::to_string(names.size()) + " training rows");
    return labels_;
  }

 private:
  std::vector<std::string> items_;
  std::vector<int> labels_;
};

}  // namespace grounded::data

namespace grounded::data {

// The inputs of a supervised node (learn.Knn, learn.SparseCoding): `train`
// rows, their `train_labels`, and `queries` rows, buffered until end of stream.
struct LabelledRows {
  RowBuffer train, queries;
  LabelBuffer labels;

  // Buffers whatever arrived at this timestamp; an error message or "".
  std::string add(const Context& ctx) {
    std::string err;
    if (ctx.has("train")) err = train.add(ctx.packet("train"));
    if (err.empty() && ctx.has("train_labels")) err = labels.add(ctx.packet("train_labels"));
    if (err.empty() && ctx.has("queries")) err = queries.add(ctx.packet("queries"));
    return err;
  }
  bool complete() const { return !train.empty() && !queries.empty(); }

  // The training rows with their labels. With skip_unlabelled, a named row whose item has no
  // label is left out (and listed in left_out) instead of being an error: e.g. the view of an
  // object whose every trial was skipped, so that no categorisation has it. Throws
  // std::invalid_argument naming the mismatch, or when no labelled row is left.
  struct Training {
    Eigen::MatrixXd values;
    std::vector<std::string> names, left_out;
    std::vector<int> labels;
  };
  Training training(bool skip_unlabelled) const {
    Training t;
    if (!skip_unlabelled || !labels.named()) {
      t.values = train.values();
      t.names = train.names();
      t.labels = labels.for_rows(t.names);
      return t;
    }
    std::vector<Eigen::Index> kept;
    for (size_t r = 0; r < train.names().size(); ++r) {
      const std::string& name = train.names()[r];
      if (const auto label = labels.find(name)) {
        kept.push_back(Eigen::Index(r));
        t.names.push_back(name);
        t.labels.push_back(*label);
      } else {
        t.left_out.push_back(name);
      }
    }
    if (kept.empty()) throw std::invalid_argument("labels: none of the " + std::to_string(train.names().size()) +
                                                  " training rows has a label");
    t.values = train.values()(kept, Eigen::all);
    return t;
  }
};

// The `unlabelled` param of the supervised nodes (learn.Knn, learn.SparseCoding).
inline Contract with_unlabelled_param(Contract c) {
  return std::move(c.param_enum(
      "unlabelled", {"error", "skip"}, "error",
      "a training row named for an item that has no label: error, or skip it (it is left out of training and "
      "named in the node's result, `left_out`: e.g. the view of an object whose every trial was skipped, so that "
      "no categorisation has it)"));
}

// The training set as the node's `unlabelled` param says; the rows left out go into the node's
// result and a note.
inline LabelledRows::Training labelled_training(Context& ctx, const LabelledRows& in) {
  LabelledRows::Training t = in.training(ctx.param<std::string>("unlabelled") == "skip");
  if (!t.left_out.empty()) {
    ctx.result()["left_out"] = t.left_out;
    std::string names;
    for (const auto& n : t.left_out) names += (names.empty() ? "" : ", ") + n;
    ctx.note("training rows without a label, left out: " + names);
  }
  return t;
}

}  // namespace grounded::data
