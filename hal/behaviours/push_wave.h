// Chapter 4's push and chapter 6's wave (issue 6), written against hal::Robot only.
//   push: "The robot pushed the object for 10 cm with an open hand", the direction "uniformly
//         selected between two choices: push-toward-self or push-toward-right-of-self" (ch4);
//   wave: "grasping the object and waving it back and forth four times" (ch6).
// The object's place and width are the experimenter's knowledge, passed in.
#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "hal/behaviours/behaviour.h"
#include "hal/interfaces/robot.h"

namespace grounded::hal {

enum class PushDirection { TowardSelf, TowardRight };  // world -x, world -y

struct PushOptions {
  double distance = 0.10;        // m the object is pushed (thesis: 10 cm)
  double gap = 0.03;             // m between the open hand and the object's side at the start
  double hand_half_depth = 0.04; // m from the grasp point to the hand's pushing face (palm and finger bulk)
  double push_height = 0.10;     // m: grasp point; the open fingertips ~1.5 cm above the table
  double clear_height = 0.35;    // m: travel above everything to the start
  // push_s: 13 cm in 0.8 s (16 cm/s). The thesis gives no speed, but its movement threshold of
  // 10 px per two frames at 20 fps means a push must move the object ~5 px a frame to be seen
  // moving: ~15 cm/s at the ZCam's distance. A 2 s push was never detected as movement.
  double travel_s = 2.5, descend_s = 1.5, push_s = 0.8, retreat_s = 1.0;
};
// Opens the hand, comes down beside the object on the side away from `direction`, pushes
// gap + distance along it, and rises. The direction is the protocol's draw.
BehaviourSpan push(Robot& robot, const Eigen::Vector2d& object_xy, double object_width_m, PushDirection direction,
                   const PushOptions& options = {});
// The thesis's draw: TowardSelf or TowardRight with probability 1/2 from `seed`.
PushDirection draw_push_direction(std::uint64_t seed);

// A sinusoidal joint oscillation about the current pose (shake and wave): joint j moves by
// amplitudes[j] * sin(2 pi f t), a new target every command_period_s, for duration_s (whole
// commands); it ends back at the start pose. Joint moves are checked by the HAL as usual.
void oscillate(Robot& robot, const Eigen::VectorXd& amplitudes, double frequency_hz, double duration_s,
               double command_period_s);

struct WaveOptions {
  int times = 4;               // back-and-forth cycles (thesis ch6: four)
  // s per cycle. Brisk, as the thesis's Fig. 6.3 calls it shaking: about 0.8 g at the hand, so a
  // block lying on a flipped object's flat base slides off (it needs mu g, 0.45-0.65 g) while the
  // walls of a container keep one inside; J1 peaks at 1.85 rad/s (the WAM allows 2). At 1.5 s
  // (0.27 g) a cube rode on the flipped bases through the whole wave.
  double period_s = 0.85;
  double shoulder_amplitude = 0.25;  // rad on J1: about +-15 cm at the hand
  double command_period_s = 0.01;
};
// Waves whatever the hand holds (call grasp_object first).
BehaviourSpan wave(Robot& robot, const WaveOptions& options = {});

}  // namespace grounded::hal
