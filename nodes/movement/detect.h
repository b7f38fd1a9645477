// Movement detection from a tracked position (Griffith 2011 §4.2.2, §5.2.3,
// §6.3.2): a feature moves at frame t when its position changed by more than
// delta between frames t−1 and t; the binary signal is then smoothed by a box
// filter of `width` frames. Parameters in the thesis: chapter 4 δ = 10 px,
// width 5 on [x,y,z]; chapter 5 δ = 2.5 px, width 3 on [x,y]; chapter 6 δ = 5
// px, width 5.
//
// Conventions the thesis leaves open, fixed here:
//  * displacement = Euclidean norm of the frame-to-frame difference over all
//    track columns (2 for [x,y], 3 for [x,y,z]); moving iff norm > delta;
//    frame 0 has no predecessor and is "not moving";
//  * box filter = centred moving average over `width` (odd) frames followed by
//    a majority vote: moving iff more than half of the frames in the window
//    move; near the ends the window is cut to the frames that exist, and a
//    tie (possible only there) counts as not moving. width 1 = no filter.
// Output: one 0/1 value per frame (frames = track rows). Deterministic, pure.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace grounded::movement {

using Signal = std::vector<std::uint8_t>;  // one 0/1 entry per frame

struct DetectOptions {
  double delta = 10.0;  // δ, displacement threshold per two consecutive frames (px)
  int width = 5;        // box filter width (odd, >= 1)
};

// track: frames × dims (dims 1..3, typically [x,y] or [x,y,z]).
// Throws std::invalid_argument on NaN/inf (naming row and column), an even or
// non-positive width, or a negative/NaN delta.
Signal detect_movement(const Eigen::MatrixXd& track, const DetectOptions& options = {});

// The raw thresholded signal, before the box filter.
Signal raw_movement(const Eigen::MatrixXd& track, double delta);

// Throws std::invalid_argument "<what>: non-finite value at row r, column c".
void check_track(const Eigen::MatrixXd& track, const std::string& what = "track");

// Majority box filter as described above.
Signal box_filter(const Signal& signal, int width);

}  // namespace grounded::movement
