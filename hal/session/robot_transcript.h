// What a session said to its robot and what the robot answered (issue 6, the `replay` binding).
//
// A RobotTranscript lists, in call order, every command a session's behaviours and experimenter
// gave the binding (waits, joint moves, Cartesian targets and their IK, straight-line moves,
// torques, hand open/grasp, trial resets, cameras on/off) and every answer they read back
// (joint state, grasp pose, grasp success, the binding's ground truth and simulated seconds),
// each with the session time and the trial/behaviour it belonged to. Sensor samples are not in
// it: they travel on the session's streams.
//
// make_recording_binding() wraps a binding so that everything passing through it is appended to
// a transcript; it forwards every call unchanged (the wrapped binding sees exactly the calls it
// would have seen, in the same order), so a recorded session gives the same bytes as one that
// is not recorded.
//
// make_replay_binding() is the `replay` binding: a robot with no physics that answers every
// query with the recorded answer and compares every command with the recorded one. The first
// command that differs (kind, or a value beyond its tolerance), a command past the end of the
// recording, or a recording left with commands the replay never gave, throws ReplayDivergence
// naming the trial, object, behaviour, session time, field, both values and the tolerance. Its
// sensors serve the samples the caller gives it at their recorded timestamps: a sample is in a
// sensor's buffer once the replay's clock has passed it. Not thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hal/interfaces/sensors.h"
#include "hal/session/session_binding.h"

namespace grounded::hal {

enum class RobotEventKind : std::uint8_t {
  // The binding's robot at the start: answer [now_ns, rate_hz of rgbd, camera 0, camera 1,
  // microphone and proprioception (0: absent), hand max force, dof, lower[dof], upper[dof],
  // max_velocity[dof], max_torque[dof]].
  Start = 0,
  // Commands (compared on replay).
  ResetTrial = 1,       // text "object|block", args [seed >> 32, seed & 0xffffffff]
  Cameras = 2,          // args [active]
  ReplaceBlock = 3,     // no args
  Wait = 4,             // args [ns]; answer [now_ns after]
  MoveJoints = 5,       // args [q..., max_speed]
  SolveTarget = 6,      // a Cartesian target solved by the binding's IK: args [x, y, z, R (9, column-major)],
                        // then the posture the IK starts from when one was asked for [q...];
                        // answer [q...] (empty: unreachable)
  MoveLinear = 7,       // args [x, y, z, R (9), duration_s]
  Torques = 8,          // args [tau...]
  HandOpen = 9,         // no args
  HandGrasp = 10,       // args [force_limit_n]
  // Queries (the recorded answer is served on replay).
  JointState = 11,      // answer [time_ns, q..., dq..., tau...]
  GraspPose = 12,       // answer [x, y, z, R (9)]
  AtTarget = 13,        // args [tolerance]; answer [arrived]
  HandSettled = 14,     // answer [settled]
  GraspSucceeded = 15,  // answer [succeeded]
  HandJoints = 16,      // answer [joint positions...]
  GraspAssist = 17,     // answer [engaged this trial]
  Truth = 18,           // answer [] (none) or [inside, off_table, object pose x y z R(9), block x y z]
  SimulatedSeconds = 19,  // answer [s]
};
constexpr int kRobotEventKinds = 20;
const char* robot_event_name(RobotEventKind kind);  // "wait", "move_joints", ...
bool is_command(RobotEventKind kind);

struct RobotEvent {
  RobotEventKind kind = RobotEventKind::Start;
  std::int64_t time_ns = 0;  // session clock when the call was made
  // Which trial and behaviour the call belonged to ("" / -1 outside a trial, behaviour "start",
  // "reset" for the experimenter's set-up).
  std::string object, block, behaviour;
  std::int64_t trial = -1;
  int attempt = 0;
  std::string text;
  std::vector<double> args, answer;
  bool operator==(const RobotEvent&) const = default;
};

// The trial and behaviour the session is in; set by hal::Session before each step.
struct RobotEventContext {
  std::string object, block, behaviour;
  std::int64_t trial = -1;
  int attempt = 0;
};

struct RobotTranscript {
  RobotEventContext context;
  std::vector<RobotEvent> events;
};

// The first difference between a replay and its recording.
class ReplayDivergence : public std::runtime_error {
 public:
  struct Details {
    std::size_t index = 0;      // of the event in the recorded transcript (0-based)
    std::size_t commands_before = 0;  // recorded commands before it (so it is command commands_before + 1)
    std::size_t recorded_commands = 0;  // in the whole recording
    RobotEvent recorded;        // kind Start with empty fields where the recording had none left
    RobotEvent now;             // what the replay issued (empty where it issued none)
    bool recorded_missing = false, now_missing = false;
    std::string field;          // "duration_s", "q3", "target.x", "object|block", "seed", "kind", ...
    std::string recorded_value, now_value;  // as printed
    std::string tolerance;                  // "exact" or a number with its unit
  };
  explicit ReplayDivergence(Details d);
  const Details& details() const { return details_; }

 private:
  Details details_;
};

// Tolerances of the comparison: positions (m), angles (rad), speeds, forces and seconds are
// compared within `value`; waits within `wait_ns`; seeds, names and kinds exactly.
struct ReplayTolerance {
  double value = 1e-9;
  std::int64_t wait_ns = 1;
};

// The sensor samples the replay robot serves (the recorded streams), each sorted by time.
struct ReplaySensorStreams {
  std::vector<RgbdSample> rgbd;
  std::vector<ImageSample> camera;
  std::vector<AudioBlock> audio;
  std::vector<ProprioSample> proprio;
};

// Records everything that passes through `inner` into `*transcript` (which must outlive the
// binding), with the context the session sets in transcript->context.
std::unique_ptr<SessionBinding> make_recording_binding(std::unique_ptr<SessionBinding> inner, RobotTranscript* transcript);

// The `replay` binding over a recorded transcript; `context` (the replaying session's
// transcript, which must outlive the binding) says which trial and behaviour the replay is in.
// Throws std::invalid_argument if the transcript does not start with its Start event.
std::unique_ptr<SessionBinding> make_replay_binding(std::vector<RobotEvent> recorded, ReplaySensorStreams sensors,
                                                    const RobotTranscript* context, ReplayTolerance tolerance = {});
// Throws ReplayDivergence if the replay binding has recorded commands the replay never gave.
void finish_replay(SessionBinding& replay_binding);

// "trial 3 of red_bucket (small_block), behaviour shake, session time 12.345 s: wait duration_s:
// recorded 4, now 3 (tolerance 1e-09)" and the like.
std::string describe(const ReplayDivergence::Details& d);

}  // namespace grounded::hal
