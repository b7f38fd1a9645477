// Helpers shared by the clustering and evaluation node adapters (cluster.*,
// eval.*): reading labels from a Labels packet or from a user's CSV (a
// Matrix), and matching a categorisation to ground truth by item name.
// Engine-facing: include only from *_node.cc files.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/packet.h"
#include "nodes/data/signals.h"
#include "nodes/data/table.h"

namespace grounded::data {

// Labels from a Labels packet, or from a one-column Matrix (io.ReadCsv of an
// `item,label` file: row names are the items; a negative cell = missing).
// Throws std::invalid_argument naming `port` and the offending row.
inline Labels labels_of(const Packet& p, const std::string& port) {
  if (p.holds<Labels>()) return p.get<Labels>();
  if (!p.holds<Table>())
    throw std::invalid_argument(port + ": expects Labels or a one-column Matrix, got " + p.type().name);
  const Table& t = p.get<Table>();
  if (t.values.cols() != 1)
    throw std::invalid_argument(port + ": a label Matrix needs one column (item,label), got " +
                                std::to_string(t.values.cols()));
  Labels out;
  out.items = t.rows;
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const double v = t.values(r, 0);
    if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e9)
      throw std::invalid_argument(port + ": label at row " + std::to_string(r) + " is not an integer: " +
                                  std::to_string(v));
    out.labels.push_back(v < 0 ? -1 : int(v));
  }
  return out;
}

// A categorisation and the truth over the same items, as integer codes.
struct MatchedTruth {
  std::vector<std::string> items;    // the labelled items (in the labels' order)
  std::vector<int> clusters;         // cluster per item (-1 = missing)
  std::vector<int> truth;            // index into `classes` per item
  std::vector<std::string> classes;  // truth class names, sorted
  size_t unused_truth = 0;           // truth items that the labels do not name
};

// Matches by item name when the labels name their items (every labelled item
// needs a truth entry; extra truth items are ignored and counted), otherwise by
// position (then the lengths must agree). Throws std::invalid_argument naming
// the first item without truth, a duplicate truth item, or the length mismatch.
inline MatchedTruth match_truth(const Labels& labels, const TruthLabels& truth) {
  if (truth.items.size() != truth.classes.size())
    throw std::invalid_argument("truth: " + std::to_string(truth.items.size()) + " items but " +
                                std::to_string(truth.classes.size()) + " classes");
  MatchedTruth m;
  m.classes = truth.classes;
  std::sort(m.classes.begin(), m.classes.end());
  m.classes.erase(std::unique(m.classes.begin(), m.classes.end()), m.classes.end());
  const auto code = [&](const std::string& c) {
    return int(std::lower_bound(m.classes.begin(), m.classes.end(), c) - m.classes.begin());
  };
  m.clusters = labels.labels;
  if (labels.items.empty()) {
    if (truth.items.size() != labels.labels.size())
      throw std::invalid_argument("labels are unnamed and hold " + std::to_string(labels.labels.size()) +
                                  " items, but truth has " + std::to_string(truth.items.size()) +
                                  " (name the items to match by name)");
    m.items = truth.items;
    for (const auto& c : truth.classes) m.truth.push_back(code(c));
    return m;
  }
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < truth.items.size(); ++i)
    if (!index.emplace(truth.items[i], i).second)
      throw std::invalid_argument("truth: item '" + truth.items[i] + "' appears twice");
  m.items = labels.items;
  for (const auto& item : labels.items) {
    auto it = index.find(item);
    if (it == index.end()) it = index.find(object_of(item));  // an interaction of a labelled object
    if (it == index.end()) throw std::invalid_argument("truth has no class for labelled item '" + item + "'");
    m.truth.push_back(code(truth.classes[it->second]));
  }
  m.unused_truth = truth.items.size() - labels.items.size();
  return m;
}

}  // namespace grounded::data

#include <memory>

#include <nlohmann/json.hpp>

#include "engine/node.h"

namespace grounded::data {

// Base of the eval.* nodes that compare `labels` with a reference stream
// (truth or another labelling). Each input keeps its latest packet; an
// evaluation runs whenever a labels packet has a reference to compare with
// (a reference that arrives later, e.g. from a collecting node, still
// pairs with the waiting labels). results.json holds the one evaluation, or
// the list of them in order when there were several.
class LabelsVersusReference : public Node {
 public:
  explicit LabelsVersusReference(std::string reference_port) : reference_port_(std::move(reference_port)) {}

  Status process(Context& ctx) override {
    if (ctx.has(reference_port_)) reference_ = ctx.packet(reference_port_);
    if (ctx.has("labels")) pending_ = ctx.packet("labels");
    if (pending_.empty() || reference_.empty()) return {};
    const Packet labels = pending_;
    pending_ = Packet();
    try {
      nlohmann::json result;
      GROUNDED_RETURN_IF_ERROR(evaluate(ctx, labels, reference_, result));
      results_.push_back(std::move(result));
    } catch (const std::invalid_argument& e) {
      return node_error(ctx, e.what());
    }
    return {};
  }

  Status close(Context& ctx) override {
    if (!pending_.empty())
      return node_error(ctx, "labels arrived but input '" + reference_port_ + "' never carried a packet");
    if (results_.size() == 1)
      ctx.result() = results_.front();
    else if (!results_.empty())
      ctx.result() = results_;
    return {};
  }

 protected:
  // Emits outputs and fills `result`; may throw std::invalid_argument.
  virtual Status evaluate(Context& ctx, const Packet& labels, const Packet& reference, nlohmann::json& result) = 0;

 private:
  std::string reference_port_;
  Packet reference_, pending_;
  std::vector<nlohmann::json> results_;
};

}  // namespace grounded::data
