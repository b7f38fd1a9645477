// hal::Robot — owns the arm, hand and sensors of one robot and its session clock (issue 6).
// The clock is int64 nanoseconds: simulated time in the sim binding, steady time on a real robot.
// Time moves only through wait() (in the sim, the world is stepped as it advances; on a real robot
// wait sleeps), so a behaviour written against this interface runs unchanged on every binding.
// Sensors a binding does not have are nullptr. Not thread-safe.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "hal/interfaces/arm.h"
#include "hal/interfaces/hand.h"
#include "hal/interfaces/sensors.h"

namespace grounded::hal {

// Where a robot's driver sends the lines it has for the person running it (a real WAM's cycle
// statistics at the end, a refused real-time priority at the start): a run's progress display
// in `grounded run`, so that they do not break its status line. A warning is a line the operator
// must see even under --quiet: the control cycle ran without real-time priority, or late. May
// be called from the driver's own threads. Empty: the driver writes them to stderr.
enum class RobotLogLevel { Note, Warning };
using RobotLog = std::function<void(RobotLogLevel level, const std::string& line)>;

class Robot {
 public:
  virtual ~Robot() = default;
  virtual Arm& arm() = 0;
  virtual Hand& hand() = 0;
  virtual Proprioception& proprioception() = 0;
  virtual RgbdCamera* rgbd() = 0;            // nullptr if absent
  virtual Camera* camera(int index) = 0;     // head cameras 0 = left, 1 = right; nullptr if absent
  virtual Microphone* microphone() = 0;      // nullptr if absent

  virtual std::int64_t now_ns() const = 0;
  // Advances the session clock by `seconds` (>= 0, finite; otherwise std::invalid_argument),
  // rounded to the binding's tick. Sensor buffers are filled on the way.
  void wait(double seconds);
  // Advances until the arm is at its target or `timeout_s` has passed; returns whether it arrived.
  bool wait_until_arrived(double timeout_s, double tolerance = 0.01);

 protected:
  virtual void advance_ns(std::int64_t ns) = 0;
  // The binding's clock tick (ns): wait_until_arrived polls every tick.
  virtual std::int64_t tick_ns() const = 0;
};

}  // namespace grounded::hal
