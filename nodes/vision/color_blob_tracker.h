// Colour-blob tracker (Griffith 2011 §4.2.2, §5.2.3, §6.3.2): each tracked
// feature (block, object, hand) is segmented by the colour range the
// experimenter gives for it; its position in a frame is the centroid of the
// largest blob, z is read "at the corresponding [x, y] position in the depth
// image", and "the last known position was used if the block or the object
// was occluded".
//
// Conventions the thesis leaves open, fixed here:
//  * occluded = no blob of at least `min_area` pixels; the position is then
//    the last known one and confidence is 0;
//  * confidence = min(1, area / expected_area); expected_area 0 (default)
//    means the area of the feature's first sighting in the interaction;
//  * depth: colour pixel (x, y) reads depth pixel (round(x * dw / cw),
//    round(y * dh / ch)) (a 640x480 colour image beside a 320x240 depth image
//    reads depth at (x/2, y/2), as the ZCam registers them); a missing reading
//    (0) takes the median of the valid readings in the blob's box scaled to
//    the depth image, and, failing that, the last known z;
//  * frames before a feature's first sighting take its first sighted
//    position (back-filled in finish()); a feature never seen in an
//    interaction is all zeros with confidence 0 (FeatureTrack::seen = false).
// Departure: the thesis does not say how blobs were cleaned; no morphology
// is applied here (min_area discards specks).
//
// Determinism: pure function of the frames (see blob.h). Not thread-safe:
// one tracker per stream.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "nodes/vision/blob.h"

namespace grounded::vision {

struct TrackedFeature {
  std::string name;            // e.g. "block"
  HsvRange range;              // the experimenter's knowledge of its colour
  double expected_area = 0.0;  // px; 0 = area at first sighting
};

struct BlobTrackerOptions {
  std::vector<TrackedFeature> features;
  int min_area = 20;  // px; smaller blobs count as "not seen"
};

struct FeatureObservation {
  bool visible = false;
  double x = 0.0, y = 0.0;  // colour-image pixels
  double z = 0.0;           // metres (0 without depth or before any reading)
  double confidence = 0.0;  // min(1, area / expected), 0 when occluded
  int area = 0;
  cv::Rect box;  // blob bounding box (empty when occluded)
};

// One interaction's positions of one feature.
struct FeatureTrack {
  std::string name;
  Eigen::MatrixXd positions;   // frames x 2 ([x, y]) or frames x 3 ([x, y, z] when depth was given)
  Eigen::VectorXd confidence;  // per frame
  bool seen = false;
};

class ColorBlobTracker {
 public:
  // Throws std::invalid_argument for no features, an empty or duplicate name
  // ("features[i].name"), a bad range or a negative expected_area / min_area.
  explicit ColorBlobTracker(BlobTrackerOptions options);

  // Measures one frame and appends it to the interaction. depth: empty, or
  // CV_32FC1 metres (any size; coordinates are scaled). Throws
  // std::invalid_argument for a non-BGR image, a non-CV_32F depth image, or
  // depth given for some frames of an interaction and not others.
  const std::vector<FeatureObservation>& update(const cv::Mat& bgr, const cv::Mat& depth = cv::Mat());

  // The interaction's tracks (one per feature, in option order), then forgets
  // the interaction (last positions included). Zero frames give 0-row tracks.
  std::vector<FeatureTrack> finish();

  // Replaces the colour range of feature `name` for the frames that follow (a session gives the
  // colours of each interaction's object). Throws std::invalid_argument for an unknown name or a
  // bad range.
  void set_range(const std::string& name, const HsvRange& range);

  size_t frames() const { return history_.size(); }
  const BlobTrackerOptions& options() const { return options_; }

 private:
  struct State {
    bool seen = false;
    double x = 0, y = 0, z = 0;
    double expected = 0;
  };
  BlobTrackerOptions options_;
  std::vector<State> state_;
  std::vector<FeatureObservation> current_;
  std::vector<std::vector<FeatureObservation>> history_;
  int depth_mode_ = -1;  // -1 unknown, 0 no depth, 1 depth
};

// z at colour pixel (x, y): the depth image scaled to the colour image's
// size, as described above; `box` (colour pixels) is the fallback region.
// Returns 0 when nothing valid is found.
double depth_at(const cv::Mat& depth, cv::Size colour_size, double x, double y, const cv::Rect& box);

}  // namespace grounded::vision
