// vision.FlowCap: the chapter-6 optical-flow correction of tracked positions
// (nodes/vision/flow_cap.h) applied to vision.ColorBlobTracker's per-frame
// output; one corrected Track per interaction.
#include "engine/registry.h"
#include "nodes/data/image.h"
#include "nodes/data/run_threads.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"
#include "nodes/vision/flow_cap.h"
#include "nodes/vision/vision_node_util.h"

namespace grounded::vision {
namespace {

// Column layout of the tracker's "frames" rows: per feature, the position
// columns and the four box columns.
struct FeatureColumns {
  std::string name;
  std::vector<Eigen::Index> position;  // x, y(, z)
  Eigen::Index bx = -1, by = -1, bw = -1, bh = -1;
};

std::vector<FeatureColumns> parse_columns(const data::Table& t) {
  auto find = [&](const std::string& name) -> Eigen::Index {
    for (size_t c = 0; c < t.columns.size(); ++c)
      if (t.columns[c] == name) return Eigen::Index(c);
    return -1;
  };
  std::vector<FeatureColumns> out;
  for (const auto& col : t.columns) {
    if (col.size() < 3 || col.compare(col.size() - 2, 2, "_x") != 0) continue;
    FeatureColumns f;
    f.name = col.substr(0, col.size() - 2);
    f.position.push_back(find(col));
    const Eigen::Index y = find(f.name + "_y"), z = find(f.name + "_z");
    f.bx = find(f.name + "_bx"), f.by = find(f.name + "_by"), f.bw = find(f.name + "_bw"), f.bh = find(f.name + "_bh");
    if (y < 0 || f.bx < 0 || f.by < 0 || f.bw < 0 || f.bh < 0)
      throw std::invalid_argument("frames: feature '" + f.name + "' lacks one of the columns " + f.name + "_y, _bx, _by, _bw, _bh");
    f.position.push_back(y);
    if (z >= 0) f.position.push_back(z);
    out.push_back(std::move(f));
  }
  if (out.empty()) throw std::invalid_argument("frames: no <feature>_x column (wire vision.ColorBlobTracker's 'frames')");
  return out;
}

}  // namespace

class FlowCapNode : public Node {
 public:
  static Contract contract() {
    return Contract("vision.FlowCap",
                    "Dense optical flow (Farneback or DIS) suppresses tracker vacillations while a blob is still and caps "
                    "its per-frame displacement at cap_factor x the largest flow vector in the blob (chapter 6)")
        .input("image", "Image", "colour frames, the ones the tracker saw")
        .input("frames", "Matrix", "vision.ColorBlobTracker's per-frame rows at the same timestamps")
        .output("track", "Track", "per interaction: corrected frames x [x, y(, z)] per feature")
        .param_float("cap_factor", 1.5, "cap = cap_factor x the largest flow magnitude in the blob (thesis: 1.5)", 0.0)
        .param_float("still_threshold", 0.5, "largest flow in the blob below this (px/frame) = still", 0.0)
        .param_enum("method", {"farneback", "dis"}, "farneback",
                    "dense flow: Farneback's polynomial expansion, or DIS (patch search + variational refinement, "
                    "~10x cheaper over a frame)")
        .param_enum("dis_preset", {"ultrafast", "fast", "medium"}, "fast", "DIS effort (method dis)")
        .param_int("winsize", 15, "Farneback averaging window (px)", 1)
        .param_int("levels", 3, "Farneback pyramid levels beyond the first", 0, 10)
        .param_int("iterations", 3, "Farneback iterations per level", 1, 100)
        .param_int("roi_margin", -1,
                   "flow only around the blobs, grown by this many px (much faster); -1: over the whole frame", -1, 10000);
  }

  Status open(Context& ctx) override {
    return data::guarded(ctx, "", [&]() -> Status {
      FlowCapOptions o;
      o.cap_factor = ctx.param<double>("cap_factor");
      o.still_threshold = ctx.param<double>("still_threshold");
      o.winsize = ctx.param<int>("winsize");
      o.levels = ctx.param<int>("levels");
      o.iterations = ctx.param<int>("iterations");
      o.roi_margin = ctx.param<int>("roi_margin");
      o.method = ctx.param<std::string>("method") == "dis" ? FlowMethod::dis : FlowMethod::farneback;
      const auto preset = ctx.param<std::string>("dis_preset");
      o.dis_preset = preset == "ultrafast" ? DisPreset::ultrafast : preset == "medium" ? DisPreset::medium : DisPreset::fast;
      cap_ = std::make_unique<FlowCap>(o);
      return {};
    });
  }

  Status process(Context& ctx) override {
    if (!ctx.has("image") || !ctx.has("frames"))
      return node_error(ctx, std::string("input '") + (ctx.has("image") ? "frames" : "image") +
                                 "' has no packet at this timestamp (image and frames must come together)");
    return data::guarded(ctx, "", [&]() -> Status {
      if (split_.ends_current(ctx)) flush(ctx);
      const auto& table = ctx.input<data::Table>("frames");
      if (columns_.empty()) columns_ = parse_columns(table);
      if (table.values.rows() != 1) throw std::invalid_argument("frames: expected one row per packet");
      std::vector<RawPosition> raw;
      for (const auto& f : columns_) {
        RawPosition r;
        r.position.resize(Eigen::Index(f.position.size()));
        for (size_t k = 0; k < f.position.size(); ++k) r.position(Eigen::Index(k)) = table.values(0, f.position[k]);
        r.box = cv::Rect(int(table.values(0, f.bx)), int(table.values(0, f.by)), int(table.values(0, f.bw)),
                         int(table.values(0, f.bh)));
        raw.push_back(std::move(r));
      }
      // Frames wait in batches: their flow regions then go to the run's threads together (the
      // same bytes on any count, and as frame by frame). A bad frame is refused here, at its time.
      cap_->push(ctx.input<data::Image>("image").bgr, raw);
      split_.add_frame(ctx);
      if (cap_->queued() >= kBatch) run_batch(ctx);
      return {};
    });
  }

  Status close(Context& ctx) override {
    if (split_.frames() == 0) return {};
    return data::guarded(ctx, "", [&]() -> Status {
      flush(ctx);
      return {};
    });
  }

 private:
  // Frames per batch: enough regions to keep a few threads busy, and at most ~15 MB of frames held.
  static constexpr std::size_t kBatch = 16;

  void run_batch(Context& ctx) {
    for (auto& out : cap_->drain(on_run_threads(ctx))) rows_.push_back(std::move(out));
  }

  void flush(Context& ctx) {
    run_batch(ctx);
    data::Track track;
    for (size_t f = 0; f < columns_.size(); ++f) {
      Eigen::MatrixXd m(Eigen::Index(rows_.size()), Eigen::Index(columns_[f].position.size()));
      for (size_t t = 0; t < rows_.size(); ++t) m.row(Eigen::Index(t)) = rows_[t][f].transpose();
      track.names.push_back(columns_[f].name);
      track.positions.push_back(std::move(m));
    }
    ctx.emit("track", std::move(track), split_.meta());
    rows_.clear();
    cap_->reset();
    split_.clear();
  }

  std::unique_ptr<FlowCap> cap_;
  std::vector<FeatureColumns> columns_;
  std::vector<std::vector<Eigen::VectorXd>> rows_;
  InteractionSplitter split_;
};
GROUNDED_REGISTER_NODE(FlowCapNode);

}  // namespace grounded::vision
