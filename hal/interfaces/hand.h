// hal::Hand — the gripper (issue 6): open, close, grasp with a force limit, grasp success.
// The force limit is checked here, whatever the binding: a limit outside (0, max_force] throws
// std::invalid_argument naming the value. Commands return at once; the fingers move while the
// Robot's clock advances. Not thread-safe.
#pragma once
#include <Eigen/Core>

namespace grounded::hal {

class Hand {
 public:
  // max_force_n: the strongest grip the hand may be asked for (N at the fingertips), > 0.
  explicit Hand(double max_force_n);
  virtual ~Hand() = default;
  Hand(const Hand&) = delete;
  Hand& operator=(const Hand&) = delete;

  double max_force() const { return max_force_n_; }
  void open() { do_open(); }
  // Closes with the hand's full force (grasp(max_force())).
  void close() { grasp(max_force_n_); }
  // Closes the fingers, squeezing with at most force_limit_n.
  void grasp(double force_limit_n);

  // Every finger has stopped (stalled on an object or at its closed limit).
  virtual bool settled() const = 0;
  // The hand holds something: closed, and at least two fingers stopped short of their closed
  // limit (they stalled on an object). Meaningful once settled().
  virtual bool grasp_succeeded() const = 0;
  // Finger joint positions (rad), binding-defined order (documented by the binding).
  virtual Eigen::VectorXd joint_positions() const = 0;

 protected:
  virtual void do_open() = 0;
  virtual void do_grasp(double force_limit_n) = 0;

 private:
  double max_force_n_;
};

}  // namespace grounded::hal
