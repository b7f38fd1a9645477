// The behaviours' options of a session (issue 6): every behaviour runs with its options struct's
// defaults (the thesis's values where it gives them) unless the session sets a field, e.g.
// "shake.duration_s=3" (hal.Session's `behaviour_params`). A replay runs the behaviours with the
// replay's options, so a changed option shows as a divergence from the recorded commands.
#pragma once
#include <string>
#include <vector>

#include "hal/behaviours/block_behaviours.h"
#include "hal/behaviours/object_behaviours.h"
#include "hal/behaviours/push_wave.h"

namespace grounded::hal {

struct BehaviourParams {
  GraspBlockOptions grasp_block;
  PositionAboveOptions position_above;  // its seed is the trial's, whatever is set here
  DropBlockOptions drop_block;
  PushOptions push;
  GraspObjectOptions grasp_object;
  MoveRightOptions move_right;
  ShakeOptions shake;
  FlipOptions flip;
  DropObjectOptions drop_object;
  WaveOptions wave;
};

// Applies "behaviour.field=value" (a number; wave.times an integer). Throws std::invalid_argument
// naming the assignment and, for an unknown behaviour or field, the valid ones.
void set_behaviour_param(BehaviourParams& params, const std::string& assignment);
BehaviourParams behaviour_params(const std::vector<std::string>& assignments);
// Every settable "behaviour.field", for messages and docs.
std::vector<std::string> behaviour_param_names();

}  // namespace grounded::hal
