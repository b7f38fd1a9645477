// movement.Detect: binary movement of every tracked feature of each Track
// packet (nodes/movement/detect.h), as one MovementSequence per packet.
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/movement/detect.h"

namespace grounded::movement {

class DetectNode : public Node {
 public:
  static Contract contract() {
    return Contract("movement.Detect",
                    "Movement of each tracked feature: displacement over two frames above delta, then a box filter")
        .input("track", "Any", "a Track, or a Matrix of positions with columns <feature>_x, <feature>_y(, _z)")
        .output("movement", "MovementSequence", "rows are features in track order, columns frames; same metadata")
        .param_float("delta", 10.0, "displacement threshold between consecutive frames (track units, px)", 0.0)
        .param_int("width", 5, "box filter width in frames (odd; 1 = none)", 1, 100001);
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("track");
    auto track = data::track_of(p);
    if (!track) return node_error(ctx, "input 'track' expects a Track or a Matrix, got " + p.type().name);
    DetectOptions o;
    o.delta = ctx.param<double>("delta");
    o.width = ctx.param<int>("width");
    const std::string item = data::item_name(p.meta(), count_++);
    data::MovementSequence out;
    out.rows = track->names;
    for (size_t f = 0; f < track->names.size(); ++f) {
      GROUNDED_RETURN_IF_ERROR(data::guarded(ctx, item + ", feature '" + track->names[f] + "'", [&]() -> Status {
        const Signal s = detect_movement(track->positions[f], o);
        if (f == 0) out.values.resize(Eigen::Index(track->names.size()), Eigen::Index(s.size()));
        if (Eigen::Index(s.size()) != out.values.cols())
          throw std::invalid_argument("has " + std::to_string(s.size()) + " frames, feature '" + track->names[0] +
                                      "' has " + std::to_string(out.values.cols()));
        for (size_t t = 0; t < s.size(); ++t) out.values(Eigen::Index(f), Eigen::Index(t)) = s[t];
        return {};
      }));
    }
    ctx.emit("movement", std::move(out));
    return {};
  }

 private:
  size_t count_ = 0;
};
GROUNDED_REGISTER_NODE(DetectNode);

}  // namespace grounded::movement
