// movement.CoMovement: the co-movement outcome features f1, f2 of each
// interaction (nodes/movement/co_movement.h), collected into one Matrix
// (rows = items <object>/<trial>, columns f1, f2) at end of stream.
#include <array>

#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/movement/co_movement.h"

namespace grounded::movement {

class CoMovementNode : public Node {
 public:
  static Contract contract() {
    return Contract("movement.CoMovement",
                    "Co-movement features per interaction: f1 = shared moving frames / object moving frames, "
                    "f2 = distance between the net displacements")
        .input("track", "Any", "a Track (or Matrix with <feature>_x... columns) holding the block and the object")
        .output("features", "Matrix", "one row per interaction (<object>/<trial>), columns f1, f2; at end of stream")
        .param_string("block", "block", "name of the block's feature in the track")
        .param_string("object", "object", "name of the object's feature in the track")
        .param_float("delta", 10.0, "movement threshold between consecutive frames (track units)", 0.0)
        .param_int("width", 5, "box filter width in frames (odd)", 1, 100001);
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("track");
    auto track = data::track_of(p);
    if (!track) return node_error(ctx, "input 'track' expects a Track or a Matrix, got " + p.type().name);
    const std::string item = data::item_name(p.meta(), rows_.size());
    const Eigen::MatrixXd* block = find(*track, ctx.param<std::string>("block"));
    const Eigen::MatrixXd* object = find(*track, ctx.param<std::string>("object"));
    if (!block || !object) {
      std::string names;
      for (const auto& n : track->names) names += (names.empty() ? "" : ", ") + n;
      return node_error(ctx, item + ": the track has no feature '" +
                                 ctx.param<std::string>(block ? "object" : "block") + "' (features: " + names + ")");
    }
    DetectOptions o;
    o.delta = ctx.param<double>("delta");
    o.width = ctx.param<int>("width");
    return data::guarded(ctx, item, [&]() -> Status {
      const CoMovement f = co_movement(*block, *object, o);
      rows_.push_back(item);
      values_.push_back({f.f1, f.f2});
      return {};
    });
  }

  Status close(Context& ctx) override {
    data::Table t;
    t.columns = {"f1", "f2"};
    t.rows = rows_;
    t.values.resize(Eigen::Index(rows_.size()), 2);
    for (size_t r = 0; r < rows_.size(); ++r)
      for (int c = 0; c < 2; ++c) t.values(Eigen::Index(r), c) = values_[r][size_t(c)];
    ctx.emit("features", std::move(t), nullptr);
    return {};
  }

 private:
  static const Eigen::MatrixXd* find(const data::Track& t, const std::string& name) {
    for (size_t i = 0; i < t.names.size(); ++i)
      if (t.names[i] == name) return &t.positions[i];
    return nullptr;
  }

  std::vector<std::string> rows_;
  std::vector<std::array<double, 2>> values_;
};
GROUNDED_REGISTER_NODE(CoMovementNode);

}  // namespace grounded::movement
