// cluster.JoinColumns: several matrices over the same items side by side, rows matched by name
// (thesis §5.4.2 (c): the 12 occurrence vectors of an object concatenated into one feature
// vector, clustered directly with X-means to compare against the consensus).
#include <map>

#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::cluster {

class JoinColumnsNode : public Node {
 public:
  static Contract contract() {
    return Contract("cluster.JoinColumns", "Matrices over the same items side by side, rows matched by name")
        .input_many("in", "Matrix", "one or more streams (a list or a pattern); rows are named items")
        .output("out", "Matrix",
                "rows: every item in first-seen order; columns <stream>:<column>; an item a matrix lacks gets "
                "`fill` there (counted in results.json)")
        .param_float("fill", 0.0, "value for an item missing from one of the matrices");
  }

  Status process(Context& ctx) override {
    for (size_t i = 0; i < ctx.input_count("in"); ++i) {
      if (!ctx.has("in", i)) continue;
      const auto& t = ctx.input<data::Table>("in", i);
      if (t.rows.size() != size_t(t.values.rows()))
        return node_error(ctx, "stream '" + ctx.input_stream("in", i) + "': rows must be named to be matched");
      parts_.push_back({ctx.input_stream("in", i), t});
      for (const auto& r : t.rows)
        if (index_.emplace(r, items_.size()).second) items_.push_back(r);
    }
    return {};
  }

  Status close(Context& ctx) override {
    if (parts_.empty()) return {};
    data::Table out;
    out.rows = items_;
    Eigen::Index cols = 0;
    for (const auto& [name, t] : parts_) cols += t.values.cols();
    out.values = Eigen::MatrixXd::Constant(Eigen::Index(items_.size()), cols, ctx.param<double>("fill"));
    Eigen::Index c0 = 0;
    size_t filled = 0;
    for (const auto& [name, t] : parts_) {
      for (Eigen::Index c = 0; c < t.values.cols(); ++c)
        out.columns.push_back(name + ":" + (size_t(c) < t.columns.size() ? t.columns[size_t(c)] : std::to_string(c)));
      for (size_t r = 0; r < t.rows.size(); ++r) out.values.row(Eigen::Index(index_.at(t.rows[r]))).segment(c0, t.values.cols()) = t.values.row(Eigen::Index(r));
      filled += items_.size() - t.rows.size();
      c0 += t.values.cols();
    }
    ctx.result() = {{"items", items_.size()}, {"columns", cols}, {"matrices", parts_.size()}, {"filled_cells", filled}};
    ctx.emit("out", std::move(out));
    return {};
  }

 private:
  std::vector<std::pair<std::string, data::Table>> parts_;
  std::vector<std::string> items_;
  std::map<std::string, size_t> index_;
};
GROUNDED_REGISTER_NODE(JoinColumnsNode);

}  // namespace grounded::cluster
