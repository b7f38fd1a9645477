// The puck emulator's arm and hand inside the ODE simulation (issue 8), so that a thesis trial
// (grasp the block, drop it into a container, ...) runs graph -> HAL wam -> CAN frames ->
// emulated pucks -> simulated world.
//
// The joints are a RigidArmPlant (torque-driven, the emulator's own model); the ODE arm of
// sim::World (right arm, index 0) follows that model's joint angles through the sim's joint
// servo, and the world is stepped as the emulator's time advances (whole world steps). The
// coupling is one-way: the ODE arm pushes objects, but contacts do not push back on the torque
// model (a departure: on the real arm, and in the sim binding, a blocked arm stops). The hand is
// the sim's hand: CLOSE / OPEN go to sim::Hand, the angles come back from its joints.
//
// Who steps the world: by default the plant (World::step, the world's own 500 Hz proprioception
// discarded: the WAM's comes over the bus); a binding with a sensor rig passes a stepper that
// steps the world through the rig (sim::SensorRig::step) and drains its frames, so that the world
// is stepped once per 1 ms, by the emulator's time alone, for the driver and the sensors alike.
//
// The world belongs to the caller and must outlive the plant. Deterministic; not thread-safe.
#pragma once
#include <functional>

#include "hal/wam/arm_plant.h"
#include "hal/wam/hand_plant.h"
#include "sim/world/world.h"

namespace grounded::hal::wam {

class SimWorldPlant : public ArmPlant, public HandPlant {
 public:
  // The model starts at the ODE arm's present joint angles. Throws std::invalid_argument if the
  // world has no robot.
  explicit SimWorldPlant(sim::World& world, RigidArmPlantOptions options = {});
  // Replaces World::step as the way one world step is taken (see the header comment); the
  // stepper must step the world exactly once.
  void set_world_stepper(std::function<void()> step_world) { step_world_ = std::move(step_world); }

  // ArmPlant: the torque model's state (what the encoders read).
  Vector7d q() const override { return model_.q(); }
  Vector7d dq() const override { return model_.dq(); }
  void step(const Vector7d& tau, bool braked, double dt) override;

  // HandPlant over sim::Hand.
  void close() override;
  void open() override;
  Eigen::Vector4d angles() const override;
  bool moving() const override;
  bool stalled(int finger) const override;

 private:
  sim::World& world_;
  RigidArmPlant model_;
  std::function<void()> step_world_;
  double pending_s_ = 0;        // emulator time not yet stepped in the world
  double command_time_s_ = -1;  // world time of the last hand command
};

}  // namespace grounded::hal::wam
