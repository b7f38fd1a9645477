// vision.ObjectCrop: the visual model's 30x30 depth image of the object
// (nodes/vision/object_crop.h) as a Matrix row of size^2 values: metres, or (depth_units: grey)
// the ZCam's 8-bit depth image, whose grey level falls linearly from 255 at the near end of its
// depth window to 0 at the far end (and for a missing reading), as the thesis's chapter-4 inputs
// ("the 320x240 ZCam depth images were scaled down to 30x30", Fig. 4.4) were.
#include <algorithm>

#include "engine/registry.h"
#include "nodes/data/image.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"
#include "nodes/vision/object_crop.h"
#include "nodes/vision/vision_node_util.h"

namespace grounded::vision {

class ObjectCropNode : public Node {
 public:
  static Contract contract() {
    return Contract("vision.ObjectCrop",
                    "Background subtraction, bounding box of the largest foreground blob, the depth image's crop "
                    "under it scaled to size x size (thesis: 30 x 30)")
        .input("image", "Image", "colour frames")
        .input("depth", "DepthImage", "depth frames at the same timestamps (any size; the box is scaled)")
        .optional_input("background", "Image",
                        "background frames (an empty table); the latest one is used. Unwired: the first colour "
                        "frame of the stream is the background")
        .output("crop", "Matrix",
                "one row of size^2 depth values (metres, or grey levels: depth_units), row-major, named <object>/<trial>")
        .output("depth_crop", "DepthImage", "the same crop as a size x size depth image")
        .output("colour_crop", "Image",
                "the colour frame under the box, 'margin' px wider on each side (clipped to the frame), at full "
                "resolution: a thumbnail of the object for the figures (io.WriteImage)")
        .param_int("threshold", 30, "per-channel colour difference (0..255) counted as foreground", 0, 255)
        .param_int("min_area", 50, "smallest foreground blob (px)", 1)
        .param_int("size", 30, "output side in pixels", 1, 1024)
        .param_bool("fill_missing", true,
                    "fill missing depth readings (0) from the neighbouring readings before scaling "
                    "(nodes/vision/object_crop.h); false: a missing reading stays 0 (0 m, or black in grey units)")
        .param_enum("emit", {"every", "first"}, "every",
                    "every: a crop for every frame with a foreground; first: only the first per interaction")
        .param_int("margin", 8, "colour_crop only: pixels added around the box on each side", 0, 10000)
        .param_enum("depth_units", {"metres", "grey"}, "metres",
                    "crop values: metres (0 = missing), or the ZCam's 8-bit depth image: 255 at near_m falling "
                    "linearly to 0 at far_m and beyond, 0 for a missing reading")
        .param_float("near_m", 0.5, "depth_units grey: the near end of the depth window (m)", 0.0)
        .param_float("far_m", 1.5, "depth_units grey: the far end of the depth window (m)", 0.0)
        .check_params([](const nlohmann::json& params, const ParamCheckEnv&) {
          std::vector<ParamProblem> out;
          const double near = params.at("near_m").get<double>(), far = params.at("far_m").get<double>();
          if (params.at("depth_units") == "grey" && !(far > near))
            out.push_back({"far_m", std::to_string(far) + " must be beyond near_m (" + std::to_string(near) + ")"});
          return out;
        });
  }

  Status open(Context& ctx) override {
    options_.threshold = ctx.param<int>("threshold");
    options_.min_area = ctx.param<int>("min_area");
    options_.size = ctx.param<int>("size");
    options_.fill_missing = ctx.param<bool>("fill_missing");
    first_only_ = ctx.param<std::string>("emit") == "first";
    grey_ = ctx.param<std::string>("depth_units") == "grey";
    near_ = ctx.param<double>("near_m");
    far_ = ctx.param<double>("far_m");
    return {};
  }

  Status process(Context& ctx) override {
    if (ctx.has("background")) background_ = ctx.input<data::Image>("background").bgr;
    if (!ctx.has("image")) return {};
    const cv::Mat& bgr = ctx.input<data::Image>("image").bgr;
    if (background_.empty()) {
      if (!ctx.wired("background")) {
        background_ = bgr;  // the first frame is the empty scene
        return {};
      }
      ++skipped_;  // no background yet
      return {};
    }
    if (!ctx.has("depth")) return node_error(ctx, "input 'depth' has no packet at this timestamp");
    if (split_.ends_current(ctx)) split_.clear();
    const bool new_interaction = split_.frames() == 0;
    split_.add_frame(ctx);
    if (first_only_ && !new_interaction && done_) return {};
    if (new_interaction) done_ = false;
    return data::guarded(ctx, "", [&]() -> Status {
      const auto crop = crop_object(bgr, background_, ctx.input<data::DepthImage>("depth").metres, options_);
      if (!crop) {
        ++empty_;
        return {};
      }
      done_ = true;
      data::Table row;
      row.values = flatten_crop(crop->depth);
      if (grey_) {
        for (Eigen::Index i = 0; i < row.values.size(); ++i) {
          const double d = row.values.data()[i];
          row.values.data()[i] = d > 0 ? std::clamp(255.0 * (far_ - d) / (far_ - near_), 0.0, 255.0) : 0.0;
        }
      }
      row.rows = {data::item_name(*split_.meta(), count_++)};
      ctx.emit("crop", std::move(row));
      if (ctx.output_wired("depth_crop")) ctx.emit("depth_crop", data::DepthImage{crop->depth});
      if (ctx.output_wired("colour_crop")) {
        const int margin = ctx.param<int>("margin");
        const cv::Rect wide(crop->box.x - margin, crop->box.y - margin, crop->box.width + 2 * margin,
                            crop->box.height + 2 * margin);
        // clone: the crop is kept (written later) while the frame it came from can go
        ctx.emit("colour_crop", data::Image{bgr(wide & cv::Rect(0, 0, bgr.cols, bgr.rows)).clone()});
      }
      return {};
    });
  }

  Status close(Context& ctx) override {
    ctx.result() = {{"crops", count_}, {"frames_without_foreground", empty_}, {"frames_before_background", skipped_}};
    return {};
  }

 private:
  ObjectCropOptions options_;
  bool first_only_ = false, done_ = false, grey_ = false;
  double near_ = 0.5, far_ = 1.5;
  cv::Mat background_;
  InteractionSplitter split_;
  size_t count_ = 0, empty_ = 0, skipped_ = 0;
};
GROUNDED_REGISTER_NODE(ObjectCropNode);

}  // namespace grounded::vision
