// Co-movement features: Griffith 2011 §4.2.3 (F = [f1, f2]); the zero-motion
// convention for f1 is ours (the thesis does not define it).
#include "nodes/movement/co_movement.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grounded::movement {

CoMovement co_movement(const Eigen::MatrixXd& block_track, const Eigen::MatrixXd& object_track,
                       const Signal& block_moving, const Signal& object_moving) {
  if (block_track.rows() == 0) throw std::invalid_argument("co_movement: block track has no frames");
  if (block_track.rows() != object_track.rows() || block_track.cols() != object_track.cols())
    throw std::invalid_argument("co_movement: block track is " + std::to_string(block_track.rows()) + "x" +
                                std::to_string(block_track.cols()) + " but object track is " +
                                std::to_string(object_track.rows()) + "x" + std::to_string(object_track.cols()));
  if (block_moving.size() != std::size_t(block_track.rows()) || object_moving.size() != block_moving.size())
    throw std::invalid_argument("co_movement: movement signals (" + std::to_string(block_moving.size()) + ", " +
                                std::to_string(object_moving.size()) + " frames) do not match the tracks (" +
                                std::to_string(block_track.rows()) + " frames)");
  check_track(block_track, "block track");
  check_track(object_track, "object track");
  long both = 0, object = 0;
  for (std::size_t t = 0; t < object_moving.size(); ++t) {
    if (object_moving[t]) {
      ++object;
      if (block_moving[t]) ++both;
    }
  }
  CoMovement f;
  f.f1 = object > 0 ? double(both) / double(object) : 0.0;
  const Eigen::Index last = block_track.rows() - 1;
  const Eigen::RowVectorXd d_object = object_track.row(last) - object_track.row(0);
  const Eigen::RowVectorXd d_block = block_track.row(last) - block_track.row(0);
  f.f2 = (d_object - d_block).norm();
  return f;
}

CoMovement co_movement(const Eigen::MatrixXd& block_track, const Eigen::MatrixXd& object_track,
                       const DetectOptions& options) {
  return co_movement(block_track, object_track, detect_movement(block_track, options),
                     detect_movement(object_track, options));
}

Eigen::MatrixXd movement_sequence(const Signal& block_moving, const Signal& object_moving) {
  if (block_moving.size() != object_moving.size())
    throw std::invalid_argument("movement_sequence: block has " + std::to_string(block_moving.size()) +
                                " frames but object has " + std::to_string(object_moving.size()));
  Eigen::MatrixXd m(2, Eigen::Index(block_moving.size()));
  for (std::size_t t = 0; t < block_moving.size(); ++t) {
    m(0, Eigen::Index(t)) = block_moving[t] ? 1.0 : 0.0;
    m(1, Eigen::Index(t)) = object_moving[t] ? 1.0 : 0.0;
  }
  return m;
}

}  // namespace grounded::movement
