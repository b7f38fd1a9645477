// The `replay` binding (hal/session/robot_transcript.h): recording a session's transcript does
// not change it; a replay on the recorded transcript and sensor samples collects the same
// interactions (the samples served at their original timestamps) and the same commands; a
// changed behaviour option is the first divergence, named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hal/session/robot_transcript.h"
#include "hal/session/session_binding.h"
#include "hal/session/session.h"

namespace grounded::hal {
namespace {

Protocol tiny() {
  Protocol p;
  p.name = "tiny";
  p.object_set = "ch5";
  p.objects = {"red_bucket"};
  p.trials = 1;
  p.look_first = false;
  p.grasp_retries = 0;
  p.sequence = {{"grasp_block"}, {"position_above"}, {"drop_block", {SensorKind::Audio, SensorKind::Proprio}}};
  return p;
}

std::vector<RecordedInteraction> run_all(Session& s) {
  std::vector<RecordedInteraction> out;
  RecordedInteraction r;
  while (s.next(r)) out.push_back(r);
  return out;
}

void expect_same(const std::vector<RecordedInteraction>& a, const std::vector<RecordedInteraction>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].behaviour, b[i].behaviour);
    EXPECT_EQ(a[i].start_ns, b[i].start_ns);
    EXPECT_EQ(a[i].end_ns, b[i].end_ns);
    EXPECT_EQ(a[i].audio.time_ns, b[i].audio.time_ns);
    EXPECT_EQ(a[i].audio.samples, b[i].audio.samples);
    ASSERT_EQ(a[i].proprio.size(), b[i].proprio.size());
    for (std::size_t k = 0; k < a[i].proprio.size(); ++k) EXPECT_EQ(a[i].proprio[k].q, b[i].proprio[k].q);
    EXPECT_EQ(a[i].truth.block_inside, b[i].truth.block_inside);
  }
}

TEST(ReplayBinding, RecordingChangesNothingAndTheReplayCollectsTheSameInteractions) {
  SessionOptions plain;
  plain.seed = 7;
  Session unrecorded(tiny(), plain);
  const auto live = run_all(unrecorded);
  ASSERT_EQ(live.size(), 1u);
  ASSERT_FALSE(live[0].audio.samples.empty());

  RobotTranscript transcript;
  SessionOptions recording = plain;
  recording.transcript = &transcript;
  Session recorded(tiny(), recording);
  expect_same(live, run_all(recorded));
  ASSERT_GT(transcript.events.size(), 20u);
  EXPECT_EQ(transcript.events.front().kind, RobotEventKind::Start);

  // The recorded sensor samples, as the session node's streams carry them (each interaction's
  // audio as one block, its proprioception stamped at its first sample).
  ReplaySensorStreams sensors;
  for (const auto& r : live) {
    sensors.audio.push_back(r.audio);
    for (auto p : r.proprio) sensors.proprio.push_back(p);
  }
  RobotTranscript now;
  SessionOptions replaying = plain;
  replaying.transcript = &now;
  auto binding = make_replay_binding(transcript.events, sensors, &now);
  SessionBinding* replay = binding.get();
  Session replayed(tiny(), replaying, std::move(binding));
  expect_same(live, run_all(replayed));
  EXPECT_NO_THROW(finish_replay(*replay));
  EXPECT_EQ(now.events, transcript.events) << "the replay issues the recorded commands and reads the recorded answers";
  EXPECT_EQ(replayed.progress().sim_seconds, recorded.progress().sim_seconds);
}

// The robot transcript of a seed-7 session of `protocol` with the session's own behaviour options.
std::vector<RobotEvent> record_commands(const Protocol& protocol, std::vector<std::string> behaviour_params = {}) {
  RobotTranscript transcript;
  SessionOptions o;
  o.seed = 7;
  o.transcript = &transcript;
  o.behaviour_params = std::move(behaviour_params);
  Session recorded(protocol, o);
  run_all(recorded);
  return transcript.events;
}

// Runs the same session on the replay of `recorded`; throws ReplayDivergence where a command differs.
void replay_commands(const std::vector<RobotEvent>& recorded, const Protocol& protocol,
                     std::vector<std::string> behaviour_params) {
  RobotTranscript now;
  SessionOptions o;
  o.seed = 7;
  o.transcript = &now;
  o.behaviour_params = std::move(behaviour_params);
  Session replayed(protocol, o, make_replay_binding(recorded, {}, &now));
  run_all(replayed);
}

TEST(ReplayBinding, AChangedBehaviourOptionIsTheFirstDivergence) {
  const std::vector<RobotEvent> recorded = record_commands(tiny());
  try {
    replay_commands(recorded, tiny(), {"grasp_block.lift_height=0.28"});
    FAIL() << "no divergence";
  } catch (const ReplayDivergence& d) {
    EXPECT_EQ(d.details().recorded.behaviour, "grasp_block");
    EXPECT_EQ(d.details().recorded.object, "red_bucket");
    EXPECT_EQ(d.details().field, "target.z");
    EXPECT_NE(std::string(d.what()).find("solve_target target.z: recorded 0.3"), std::string::npos) << d.what();
  }
}

// The protocol's behaviour_params sit between the defaults and the session's own: a session whose
// protocol sets an option gives the commands of one that sets it itself, and the session's own
// setting wins over its protocol's.
TEST(ReplayBinding, TheProtocolsBehaviourOptionsApplyUnderTheSessionsOwn) {
  Protocol lifted = tiny();
  lifted.behaviour_params = {"grasp_block.lift_height=0.28"};
  const std::vector<RobotEvent> recorded = record_commands(lifted);
  EXPECT_NO_THROW(replay_commands(recorded, tiny(), {"grasp_block.lift_height=0.28"}))
      << "the protocol's option was not applied";
  EXPECT_THROW(replay_commands(recorded, lifted, {"grasp_block.lift_height=0.3"}), ReplayDivergence)
      << "the session's own option must win over its protocol's";
}

// A Cartesian move from a posture is recorded with its posture (after the target's 12 values), and
// a replay that asks from another posture diverges there, naming the joint.
TEST(ReplayBinding, ThePostureOfACartesianMoveIsRecordedAndCompared) {
  SessionBindingSettings settings;
  settings.sensor_noise = false;
  settings.zcam = settings.head_cameras = false;
  RobotTranscript transcript;
  auto recording = make_recording_binding(make_session_binding("sim", settings), &transcript);
  Arm& arm = recording->robot().arm();
  const Eigen::Isometry3d target = palm_down_at(Eigen::Vector3d(0.55, -0.35, 0.35), -M_PI / 2);
  Eigen::VectorXd posture(7);
  posture << -0.80, 0.78, 0.78, 1.87, -0.74, 0.83, -2.72;
  arm.move_cartesian(target, 1.0, posture);
  const auto solved = std::find_if(transcript.events.begin(), transcript.events.end(),
                                   [](const RobotEvent& e) { return e.kind == RobotEventKind::SolveTarget; });
  ASSERT_NE(solved, transcript.events.end());
  ASSERT_EQ(solved->args.size(), 12u + 7u);
  EXPECT_EQ(solved->args[12 + 3], 1.87);

  RobotTranscript same_context, other_context;
  auto same = make_replay_binding(transcript.events, {}, &same_context);
  same->robot().arm().move_cartesian(target, 1.0, posture);
  finish_replay(*same);
  auto other = make_replay_binding(transcript.events, {}, &other_context);
  Eigen::VectorXd moved = posture;
  moved[3] = 1.5;
  try {
    other->robot().arm().move_cartesian(target, 1.0, moved);
    FAIL() << "no divergence";
  } catch (const ReplayDivergence& d) {
    EXPECT_EQ(d.details().field, "posture4");
  }
}

TEST(ReplayBinding, BehaviourParamsAreCheckedByName) {
  BehaviourParams p = behaviour_params({"shake.duration_s=3", "wave.times=2"});
  EXPECT_EQ(p.shake.duration_s, 3.0);
  EXPECT_EQ(p.wave.times, 2);
  auto error_of = [&](const std::string& assignment) {
    try {
      set_behaviour_param(p, assignment);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A misspelt field lists its behaviour's fields, a misspelt behaviour the behaviours with fields.
  EXPECT_EQ(error_of("shake.length=3"),
            "behaviour_params: 'shake.length=3': unknown behaviour field 'shake.length' (shake's fields: duration_s, "
            "frequency_hz, shoulder_amplitude, wrist_amplitude, command_period_s)");
  EXPECT_EQ(error_of("shaek.duration_s=3"),
            "behaviour_params: 'shaek.duration_s=3': unknown behaviour field 'shaek.duration_s' (no behaviour 'shaek' "
            "has fields; those that do: grasp_block, position_above, drop_block, push, grasp_object, move_right, shake, "
            "flip, drop_object, wave)");
  EXPECT_THROW(set_behaviour_param(p, "shake.duration_s=fast"), std::invalid_argument);
  EXPECT_THROW(set_behaviour_param(p, "wave.times=1.5"), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::hal
