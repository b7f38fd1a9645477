// Optical-flow correction of tracked blob positions (Griffith 2011 §6.3.2):
// "The optical flow was used to eliminate small vacillations of the feature
// position during periods of no movement ... the displacement of the blob
// from frame to frame was capped at 1.5 times the magnitude of the largest
// vector in the segment of the optical flow field corresponding to the color
// blob."
//
// Per feature and frame t > 0, with F = dense flow from frame t-1 to t and
// m = the largest |F| inside the feature's blob box of frame t-1 (of frame t
// when it was occluded at t-1):
//   * still (m < still_threshold): the position stays at the previous output;
//   * otherwise d = raw_t - out_{t-1} is shortened to cap_factor * m when
//     longer: out_t = out_{t-1} + d.
// No box at t-1 nor t (occluded throughout): out_t = out_{t-1}. Frame 0 and
// the first frame after reset() pass the raw position through. z (a third
// column, when present) passes through uncorrected: the flow is 2-D.
//
// Departures: OpenCV's dense flow (video module) instead of Sun et al.
// (2010), which the thesis ran offline in Matlab: Farneback's polynomial
// expansion (the default) or DIS (Kroeger et al. 2016: coarse-to-fine patch
// search, then a variational refinement, as Sun et al.'s is variational),
// which for a 640x480 frame costs ~5 ms against Farneback's ~51 ms
// (bench/vision: BM_FlowCap, three features). "Segment of the flow field
// corresponding to the blob" is read as the blob's bounding box in the
// earlier frame, where the flow vectors start.
//
// Determinism: OpenCV's Farneback splits its smoothing passes into row
// stripes by thread count, which changes the last bits of the flow, and DIS
// its patch search. The constructor therefore calls cv::setNumThreads(0)
// (OpenCV sequential, for the whole process), so results are bit-identical
// on any machine thread count. Not thread-safe: one FlowCap per stream.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "nodes/data/parallel_for.h"

namespace grounded::vision {

enum class FlowMethod { farneback, dis };
// cv::DISOpticalFlow's presets: patch search and refinement effort, cheapest first.
enum class DisPreset { ultrafast, fast, medium };

struct FlowCapOptions {
  double cap_factor = 1.5;       // the thesis's 1.5 x the largest flow vector
  double still_threshold = 0.5;  // px/frame; largest flow in the blob below this = still
  FlowMethod method = FlowMethod::farneback;
  DisPreset dis_preset = DisPreset::fast;  // method dis only
  // cv::calcOpticalFlowFarneback parameters (OpenCV's documented example values); method farneback only.
  double pyr_scale = 0.5;
  int levels = 3;
  int winsize = 15;
  int iterations = 3;
  int poly_n = 5;
  double poly_sigma = 1.2;
  // >= 0: flow is computed only around each feature's blob (the box of this frame's and the last
  // one's), grown by this many pixels, instead of over the whole frame: what the cap reads is
  // the flow inside the blobs, and a 640x480 Farneback pass costs ~100 ms. The pyramid needs room
  // at the region's borders: 64 px matched the whole-frame flow in the blobs within 0.5 px in the
  // tests, 24 px did not. -1: the whole frame.
  int roi_margin = -1;
};

// One feature's raw tracker output for a frame.
struct RawPosition {
  Eigen::VectorXd position;  // [x, y] or [x, y, z]
  cv::Rect box;              // blob box in this frame; empty = occluded
};

class FlowCap {
 public:
  // Throws std::invalid_argument naming a bad option (cap_factor <= 0,
  // still_threshold < 0, pyr_scale outside (0, 1), levels < 0, winsize < 1,
  // iterations < 1, poly_n not 5 or 7, poly_sigma <= 0).
  explicit FlowCap(FlowCapOptions options = {});

  // The corrected positions of every feature for this frame (same order and
  // dims as `raw`). Throws std::invalid_argument for a non-BGR image, a size
  // change within an interaction, or a feature count / dims change. With
  // roi_margin >= 0 the features' regions are independent flow problems and
  // go to `parallel` (nodes/data/parallel_for.h); each is computed exactly as
  // alone, so the result does not depend on it.
  std::vector<Eigen::VectorXd> update(const cv::Mat& bgr, const std::vector<RawPosition>& raw,
                                      const ParallelFor& parallel = serial_for);

  // update() in two halves, for a batch of frames: push() checks a frame (throwing what update()
  // would for it) and queues it; drain() returns the queued frames' corrected positions, frame by
  // frame the same as update() on each. A frame's flow does not depend on the corrected
  // positions, so drain() gives every queued frame's regions to `parallel` at once (more work side
  // by side than one frame's two or three regions); only the cap runs in order. push() holds the
  // image (a cv::Mat header, not a copy) until drain(): the caller must not write to it meanwhile.
  // update() throws std::logic_error while frames are queued (it would drain them unseen).
  void push(const cv::Mat& bgr, const std::vector<RawPosition>& raw);
  std::vector<std::vector<Eigen::VectorXd>> drain(const ParallelFor& parallel = serial_for);
  std::size_t queued() const { return queue_bgr_.size(); }

  // The largest flow magnitude (px) inside `box` of the last flow field; 0
  // before the second frame.
  double max_flow_in(const cv::Rect& box) const;

  // Forget the previous frame (a new interaction) and any queued ones.
  void reset();

  const FlowCapOptions& options() const { return options_; }

 private:
  // Flow magnitudes over one region of a frame: the whole frame, or one feature's region
  // (roi_margin >= 0), with the frame rectangle it covers.
  struct FlowField {
    cv::Rect where;
    cv::Mat magnitude;
  };
  // Throws what update() throws for this frame, given the frame before it (none: the first).
  void check_frame(const cv::Mat& bgr, const std::vector<RawPosition>& raw, const cv::Size* before_size,
                   const std::vector<RawPosition>* before_raw) const;
  // Where flow is computed between a frame with `prev` and the next with `raw`.
  std::vector<cv::Rect> flow_regions(const cv::Rect& frame, const std::vector<RawPosition>& prev,
                                     const std::vector<RawPosition>& raw) const;
  static double max_flow_in(const std::vector<FlowField>& fields, const cv::Rect& box);
  // The corrected positions of a frame from its flow fields; advances prev_raw_ and prev_out_.
  std::vector<Eigen::VectorXd> cap(const std::vector<FlowField>& fields, const std::vector<RawPosition>& raw);

  FlowCapOptions options_;
  // The last frame's flow fields.
  cv::Mat prev_gray_;
  std::vector<FlowField> flow_;
  std::vector<RawPosition> prev_raw_;
  std::vector<Eigen::VectorXd> prev_out_;
  std::vector<cv::Mat> queue_bgr_;  // pushed, not yet drained
  std::vector<std::vector<RawPosition>> queue_raw_;
};

// Dense Farneback flow (CV_32FC2) from prev to next (CV_8UC1 grey images).
cv::Mat farneback_flow(const cv::Mat& prev_gray, const cv::Mat& next_gray, const FlowCapOptions& options);

// OpenCV's DIS refuses images under 12 px on both sides; FlowCap keeps its frames and regions at
// least this long on each (a smaller region is grown about its centre inside the frame).
inline constexpr int kMinDisSide = 16;
// Dense DIS flow (CV_32FC2) from prev to next (CV_8UC1 grey images of the same size, one side >= 12 px).
cv::Mat dis_flow(const cv::Mat& prev_gray, const cv::Mat& next_gray, DisPreset preset);

// The options' method.
cv::Mat dense_flow(const cv::Mat& prev_gray, const cv::Mat& next_gray, const FlowCapOptions& options);

}  // namespace grounded::vision
