// Co-movement outcome features and movement sequences.
//
// Outcome features F = [f1, f2] (Griffith 2011 §4.2.3, SPEC R4):
//   f1 = (#frames where block and object both move) / (#frames the object moves);
//   f2 = ‖Δpos(object) − Δpos(block)‖, Δpos = last position − first position
//        over the recorded interval (the push), in the track's units.
// When the object never moves f1 is defined as 0 (no co-movement was seen),
// not NaN.
//
// Movement sequence (§5.2.3): M = [m_1 … m_l], m_j ∈ {0,1}²; row 0 = block,
// row 1 = object, one column per frame, as doubles so that it can feed the SOM
// directly.
#pragma once

#include "nodes/movement/detect.h"

#include <Eigen/Core>

namespace grounded::movement {

struct CoMovement {
  double f1 = 0.0;  // fraction of the object's moving frames in which the block moves too
  double f2 = 0.0;  // distance between the two net displacements
};

// Tracks are frames × dims with equal shapes; signals have one entry per frame.
// Throws std::invalid_argument on mismatched lengths/shapes, empty tracks or
// non-finite positions.
CoMovement co_movement(const Eigen::MatrixXd& block_track, const Eigen::MatrixXd& object_track,
                       const Signal& block_moving, const Signal& object_moving);

// Detects movement on both tracks with `options`, then computes the features.
CoMovement co_movement(const Eigen::MatrixXd& block_track, const Eigen::MatrixXd& object_track,
                       const DetectOptions& options = {});

// 2 × frames matrix of 0/1 (row 0 block, row 1 object). Throws on length mismatch.
Eigen::MatrixXd movement_sequence(const Signal& block_moving, const Signal& object_moving);

}  // namespace grounded::movement
