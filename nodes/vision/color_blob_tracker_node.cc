// vision.ColorBlobTracker: per-frame colour-blob positions of the tracked
// features (nodes/vision/color_blob_tracker.h), gathered into one Track per
// interaction.
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "engine/registry.h"
#include "nodes/data/image.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"
#include "nodes/vision/color_blob_tracker.h"
#include "nodes/vision/vision_node_util.h"

namespace grounded::vision {
namespace {

std::pair<int, int> bounds(const nlohmann::json& f, const std::string& what, const char* key, int lo, int hi) {
  if (!f.contains(key)) return {lo, hi};
  const auto& b = f.at(key);
  if (!b.is_array() || b.size() != 2 || !b[0].is_number_integer() || !b[1].is_number_integer())
    throw std::invalid_argument(what + "." + key + ": expected [min, max] integers");
  return {b[0].get<int>(), b[1].get<int>()};
}

// features: [{name, h: [min, max], s: [min, max], v: [min, max], expected_area}]
std::vector<TrackedFeature> parse_features(const nlohmann::json& j) {
  if (!j.is_array() || j.empty()) throw std::invalid_argument("features: expected a non-empty list");
  std::vector<TrackedFeature> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& f = j[i];
    const std::string what = "features[" + std::to_string(i) + "]";
    if (!f.is_object()) throw std::invalid_argument(what + ": expected {name, h, s, v}");
    for (const auto& [k, v] : f.items())
      if (k != "name" && k != "h" && k != "s" && k != "v" && k != "expected_area")
        throw std::invalid_argument(what + ": unknown key '" + k + "' (name, h, s, v, expected_area)");
    if (!f.contains("name") || !f["name"].is_string()) throw std::invalid_argument(what + ".name: expected a string");
    TrackedFeature t;
    t.name = f["name"].get<std::string>();
    std::tie(t.range.h_min, t.range.h_max) = bounds(f, what, "h", 0, 179);
    std::tie(t.range.s_min, t.range.s_max) = bounds(f, what, "s", 0, 255);
    std::tie(t.range.v_min, t.range.v_max) = bounds(f, what, "v", 0, 255);
    if (f.contains("expected_area")) {
      if (!f["expected_area"].is_number()) throw std::invalid_argument(what + ".expected_area: expected a number");
      t.expected_area = f["expected_area"].get<double>();
    }
    out.push_back(std::move(t));
  }
  return out;
}

BlobTrackerOptions tracker_options(const nlohmann::json& params) {
  BlobTrackerOptions o;
  o.features = parse_features(params.at("features"));
  o.min_area = params.at("min_area").get<int>();
  return o;
}

}  // namespace

class ColorBlobTrackerNode : public Node {
 public:
  static Contract contract() {
    return Contract("vision.ColorBlobTracker",
                    "Centroid of the largest blob of each colour-segmented feature per frame, z from depth, last "
                    "known position while occluded; one Track per interaction")
        .input("image", "Image", "colour frames")
        .optional_input("depth", "DepthImage", "depth frames at the same timestamps (any size; coordinates scaled)")
        .optional_input("colours", "Matrix",
                        "colour ranges for the frames that follow (hal.Session output 'colours'): rows named by "
                        "feature, columns h_min, h_max, s_min, s_max, v_min, v_max; features not named keep theirs")
        .output("track", "Track", "per interaction (metadata object/trial/behaviour change, or end): frames x "
                                  "[x, y(, z)] per feature, pixels and metres")
        .output("confidence", "Matrix", "per interaction: frames x features, min(1, area / expected), 0 = occluded")
        .output("frames", "Matrix", "per frame: one row, columns <f>_x, <f>_y(, <f>_z), <f>_conf, <f>_bx, <f>_by, "
                                    "<f>_bw, <f>_bh (blob box; 0 size = occluded), for vision.FlowCap")
        .param_any("features", std::nullopt,
                   "tracked features: [{name, h: [min, max], s: [min, max], v: [min, max], expected_area}] in "
                   "OpenCV HSV (H 0..179, wraps when min > max; S, V 0..255); the experimenter's colours")
        .param_int("min_area", 20, "blobs smaller than this (px) count as not seen", 1)
        .check_params([](const nlohmann::json& params, const ParamCheckEnv&) {
          std::vector<ParamProblem> out;
          // the tracker checks the ranges, names and areas as it is made
          check_parse(out, "features", [&] { ColorBlobTracker{tracker_options(params)}; });
          return out;
        });
  }

  Status open(Context& ctx) override {
    return data::guarded(ctx, "", [&]() -> Status {
      tracker_ = std::make_unique<ColorBlobTracker>(tracker_options(ctx.params()));
      return {};
    });
  }

  Status process(Context& ctx) override {
    if (ctx.has("colours")) {
      Status s = apply_colours(ctx, ctx.input<data::Table>("colours"));
      if (!s) return s;
    }
    if (!ctx.has("image")) return {};  // a depth frame alone: nothing to track
    if (split_.ends_current(ctx)) flush(ctx);
    cv::Mat depth;
    if (ctx.wired("depth")) {
      if (!ctx.has("depth"))
        return node_error(ctx, "input 'depth' is wired but has no packet at this timestamp (it must carry one "
                               "with every colour frame)");
      depth = ctx.input<data::DepthImage>("depth").metres;
    }
    return data::guarded(ctx, "", [&]() -> Status {
      const auto& obs = tracker_->update(ctx.input<data::Image>("image").bgr, depth);
      split_.add_frame(ctx);
      if (ctx.output_wired("frames")) ctx.emit("frames", frame_row(obs, !depth.empty()));
      return {};
    });
  }

  Status close(Context& ctx) override {
    if (split_.frames() > 0) flush(ctx);
    note_never_seen(ctx);
    return {};
  }

 private:
  Status apply_colours(Context& ctx, const data::Table& t) {
    static const char* kColumns[] = {"h_min", "h_max", "s_min", "s_max", "v_min", "v_max"};
    if (t.values.cols() != 6 || t.rows.size() != size_t(t.values.rows()))
      return node_error(ctx, "input 'colours': expected rows named by feature and 6 columns h_min..v_max");
    for (int c = 0; c < 6; ++c)
      if (t.columns.size() == 6 && t.columns[c] != kColumns[c])
        return node_error(ctx, std::string("input 'colours': column ") + std::to_string(c) + " is '" + t.columns[c] +
                                   "', expected '" + kColumns[c] + "'");
    return data::guarded(ctx, "input 'colours'", [&]() -> Status {
      for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
        const bool tracked = std::any_of(tracker_->options().features.begin(), tracker_->options().features.end(),
                                         [&](const TrackedFeature& f) { return f.name == t.rows[r]; });
        if (!tracked) continue;  // a colour for a feature this tracker does not follow
        const auto v = [&](int c) { return int(t.values(r, c)); };
        tracker_->set_range(t.rows[r], HsvRange{v(0), v(1), v(2), v(3), v(4), v(5)});
      }
      return {};
    });
  }

  data::Table frame_row(const std::vector<FeatureObservation>& obs, bool with_z) const {
    data::Table t;
    const auto& features = tracker_->options().features;
    std::vector<double> v;
    for (size_t f = 0; f < obs.size(); ++f) {
      const std::string& n = features[f].name;
      const auto& o = obs[f];
      t.columns.push_back(n + "_x"), v.push_back(o.x);
      t.columns.push_back(n + "_y"), v.push_back(o.y);
      if (with_z) t.columns.push_back(n + "_z"), v.push_back(o.z);
      t.columns.push_back(n + "_conf"), v.push_back(o.confidence);
      t.columns.push_back(n + "_bx"), v.push_back(o.box.x);
      t.columns.push_back(n + "_by"), v.push_back(o.box.y);
      t.columns.push_back(n + "_bw"), v.push_back(o.box.width);
      t.columns.push_back(n + "_bh"), v.push_back(o.box.height);
    }
    t.values = Eigen::Map<const Eigen::RowVectorXd>(v.data(), Eigen::Index(v.size()));
    return t;
  }

  void flush(Context& ctx) {
    const auto tracks = tracker_->finish();
    data::Track track;
    data::Table conf;
    conf.values.resize(tracks.empty() ? 0 : tracks[0].confidence.size(), Eigen::Index(tracks.size()));
    for (size_t f = 0; f < tracks.size(); ++f) {
      track.names.push_back(tracks[f].name);
      track.positions.push_back(tracks[f].positions);
      conf.columns.push_back(tracks[f].name);
      conf.values.col(Eigen::Index(f)) = tracks[f].confidence;
      if (!tracks[f].seen) {
        NeverSeen& n = never_seen_[f];
        if (n.named.size() < NeverSeen::kNamed) n.named.push_back(data::item_name(*split_.meta(), count_));
        ++n.count;
      }
    }
    ctx.emit("track", std::move(track), split_.meta());
    if (ctx.output_wired("confidence")) ctx.emit("confidence", std::move(conf), split_.meta());
    split_.clear();
    ++count_;
  }

  // One note a feature for the whole run (a block hidden in a tall container is never seen in
  // hundreds of a chapter's interactions), naming the first few.
  struct NeverSeen {
    static constexpr size_t kNamed = 3;
    size_t count = 0;
    std::vector<std::string> named;  // the first kNamed interactions
  };
  void note_never_seen(Context& ctx) const {
    const auto& features = tracker_->options().features;
    for (const auto& [f, n] : never_seen_) {
      std::string named;
      for (const auto& item : n.named) named += (named.empty() ? "" : ", ") + item;
      if (n.count > n.named.size()) named += " and " + std::to_string(n.count - n.named.size()) + " more";
      ctx.note("feature '" + features[f].name + "' never seen in " + std::to_string(n.count) + " of " +
               std::to_string(count_) + " interactions (their tracks of it are all zeros): " + named);
    }
  }

  std::unique_ptr<ColorBlobTracker> tracker_;
  InteractionSplitter split_;
  size_t count_ = 0;
  std::map<size_t, NeverSeen> never_seen_;  // by feature index
};
GROUNDED_REGISTER_NODE(ColorBlobTrackerNode);

}  // namespace grounded::vision
