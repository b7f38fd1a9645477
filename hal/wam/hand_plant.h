// What moves the emulated BarrettHand's fingers when the puck emulator should not use its own
// fixed-speed finger model (issue 8): e.g. the simulation's hand (SimWorldPlant).
#pragma once
#include <Eigen/Core>

namespace grounded::hal::wam {

class HandPlant {
 public:
  virtual ~HandPlant() = default;
  virtual void close() = 0;  // CMD CLOSE on the finger pucks
  virtual void open() = 0;   // CMD OPEN or HI
  virtual Eigen::Vector4d angles() const = 0;  // inner F1..F3, spread (rad)
  virtual bool moving() const = 0;             // any finger still travelling
  virtual bool stalled(int finger) const = 0;  // finger 0..2 stopped on something short of closed
};

}  // namespace grounded::hal::wam
