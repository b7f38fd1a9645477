// Runs a Protocol on the sim binding (issue 6): for every trial the experimenter resets the object
// and the block, the behaviours run in sequence, and each recorded behaviour becomes one
// RecordedInteraction with the samples of the sensors the protocol names, cut to the behaviour's
// span on the session clock. The engine's hal.Session node turns them into packets.
//
// Order: round robin (trial 0 with every object, then trial 1 with every object, ...; chapter 5)
// or object by object. Every object is tried with every block. A trial whose grasp fails (block
// or object) is repeated with a fresh seed, at most Protocol::grasp_retries times; interactions
// are released only when their trial completes, so a failed attempt leaves nothing behind. A
// trial that still fails is skipped (SessionProgress::skipped) and the session goes on. An
// object's look (Protocol::look_first) is taken at the start of its first scheduled trial, once,
// and kept even if that trial's grasps then fail.
//
// Knowledge: behaviours get the experimenter's marks and the object's size and colour from the
// object-set file (what the person running the thesis's robot knew), never the world's state.
// Ground truth (block inside at the end of the behaviour, the object's label) is filled into the
// separate `truth` fields for evaluation only.
//
// Worlds of their own (the sim binding the session makes itself): every trial runs in a world
// built fresh for it (session_unit.h), seeded from the session seed and the trial's identity,
// and the session clock is continued across trials by shifting each trial's times. So a trial
// depends on nothing that ran before it, and SessionOptions::workers > 1 runs trials in that many
// worker processes (trial_workers.h) with the same bytes out, in protocol order. Other bindings
// (wam:*, a binding given by the caller such as the replay binding) are one robot for the whole
// session: trials run one after another on it, in this process.
//
// Determinism: the trial seed is SplitMix64 of (session seed, object, block, trial, attempt);
// everything is simulated time; same protocol and seed give the same interactions, bit for bit,
// for any number of workers. Cameras render only while a behaviour records rgbd or camera, and
// the session's own rigs have only the cameras the protocol records (protocol_records). Not
// thread-safe.
//
// Bindings (SessionOptions::binding, hal/session/session_binding.h): "sim" (default),
// "wam:emulated" (the WAM driver over the emulated CAN bus, the world's arm its joints, cameras
// and microphone from the simulation's rig) and "wam:IF" (a real WAM on SocketCAN IF: no world,
// no ground truth, trials set up by the operator). A protocol that records a sensor the binding
// lacks is refused when the session starts, naming the step and the sensor.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hal/interfaces/sensors.h"
#include "hal/session/behaviour_params.h"
#include "hal/session/protocol.h"
#include "hal/session/robot_transcript.h"
#include "hal/session/session_binding.h"
#include "sim/objects/object_spec.h"
#include "sim/world/experimenter.h"
#include "sim/world/world.h"


namespace grounded::hal {

struct SessionUnit;  // session_unit.h
struct UnitResult;
class TrialWorkers;  // trial_workers.h

struct SessionOptions {
  std::uint64_t seed = 1;
  int trials = -1;                 // >= 0 overrides Protocol::trials
  bool sensor_noise = true;        // depth/pixel noise and room noise
  sim::WorldConfig world{};        // base physics settings; seed and grasp_assist are the session's
  std::string binding = "sim";     // "sim", "wam:emulated", "wam:IF" (make_session_binding)
  OperatorPrompt operator_prompt{};  // wam:IF: how the operator is asked to set a trial up
  RobotLog robot_log{};              // wam:IF, wam:udp: the driver's lines (robot.h); empty: stderr
  wam::VirtualCanBus::Monitor wam_bus_monitor{};  // wam:emulated: sees every frame on the bus (tests)
  // The behaviours' options, "behaviour.field=value" (behaviour_params.h), over the protocol's own
  // (Protocol::behaviour_params) over the defaults (the thesis's values).
  std::vector<std::string> behaviour_params{};
  // Set: every command given to the binding and every answer read from it is appended here,
  // tagged with the trial and behaviour (robot_transcript.h); the binding sees the same calls.
  RobotTranscript* transcript = nullptr;
  // Worker processes for the trials, where each trial has a world of its own (the sim binding
  // the session makes); ignored elsewhere. The results are the same for any count.
  int workers = 1;
};

struct InteractionTruth {           // evaluation only: never given to a learning node
  std::string label;               // "container" / "non-container"
  bool known = true;               // false where the binding has no ground truth (a real robot)
  bool block_inside = false;       // at the end of the behaviour
  bool block_off_table = false;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  // at the end of the behaviour
  Eigen::Vector3d block_position = Eigen::Vector3d::Zero();
};

struct RecordedInteraction {
  std::string object, block, behaviour;
  std::int64_t trial = 0;          // 0-based per object: block index * trials + trial with that block
  int attempt = 0;                 // how many failed attempts this trial had before
  std::uint64_t seed = 0;          // the trial's seed
  bool grasp_assist_engaged = false;
  std::int64_t start_ns = 0, end_ns = 0;
  std::vector<RgbdSample> rgbd;
  std::vector<ImageSample> camera;     // head camera 0
  AudioBlock audio;                    // the behaviour's whole span, one block
  std::vector<ProprioSample> proprio;
  std::map<std::string, ColourRange> colours;  // block, hand, object: the experimenter's colours
  InteractionTruth truth;
};

struct SessionProgress {
  std::int64_t trials_done = 0, trials_total = 0, failed_attempts = 0;
  std::int64_t assisted_trials = 0;  // trials done in which the sim's grasp assist had engaged by the
                                     // end of a recorded interaction
  std::vector<std::string> skipped;  // trials given up after Protocol::grasp_retries failed grasps
  double sim_seconds = 0;
};

// A protocol's objects (its subset of the object set, in its order; every object when none is
// chosen) and its blocks, as a session takes them. Throw std::invalid_argument naming the
// protocol field of a name the object set or the shipped blocks lack.
std::vector<sim::LabelledObject> session_objects(const Protocol& protocol);
std::vector<sim::BlockSpec> session_blocks(const Protocol& protocol);
// The fields those errors name when the names came from the session's subset, not the file.
inline constexpr const char* kObjectsSubsetField = "objects (a session's subset)";
inline constexpr const char* kBlocksSubsetField = "blocks (a session's subset)";

class Session {
 public:
  // Throws std::invalid_argument for an unknown object, block, behaviour parameter or binding, or
  // a sensor recorded that the binding lacks; what make_session_binding throws.
  Session(Protocol protocol, SessionOptions options = {});
  // On a binding made by the caller (options.binding and the settings it takes are then unused).
  Session(Protocol protocol, SessionOptions options, std::unique_ptr<SessionBinding> binding);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Runs the session up to the next recorded interaction; false when every trial is done.
  bool next(RecordedInteraction& out);
  const SessionProgress& progress() const { return progress_; }
  const Protocol& protocol() const { return protocol_; }
  // The objects of the session, in protocol order, with their labels (evaluation only).
  const std::vector<sim::LabelledObject>& objects() const { return objects_; }
  // A colour frame of the empty table before anything was placed (a background for cropping).
  const RgbdSample& background() const { return background_; }
  // The binding the session runs on; with worlds of their own, the one of the trial run last in
  // this process (the one that took the background, when trials run in workers).
  SessionBinding& binding() { return *binding_; }
  // Worker processes running trials (0: trials run in this process).
  int workers() const;

 private:
  using TrialRef = SessionUnit;
  UnitResult run_unit(const TrialRef& t);        // on binding_; exceptions propagate
  UnitResult run_own_world_unit(std::size_t u);  // in a world made for it; exceptions in the result
  void take_unit(UnitResult r);                  // into ready_, progress_ and the transcript
  bool run_trial(const TrialRef& t, std::vector<RecordedInteraction>& look);  // false: a grasp failed
  void run_step(const ProtocolStep& step, const TrialRef& t, std::uint64_t seed, bool& grasp_ok, bool whole_trial_cameras);
  RecordedInteraction collect(const ProtocolStep& step, const TrialRef& t, std::int64_t start_ns);
  void discard_buffers();
  void set_context(const TrialRef& t, const std::string& behaviour);  // of transcript_
  void start(std::unique_ptr<SessionBinding> binding);
  void check_sensors() const;
  std::uint64_t trial_seed(const TrialRef& t, int attempt) const;
  std::string trial_name(const TrialRef& t) const;  // "object/trial (block)"

  // The experimenter's marks: where they put the object and the block, which is all the
  // behaviours may know of where things are (never the world's poses).
  Eigen::Vector2d object_mark() const { return {experimenter_config_.object_mark.x, experimenter_config_.object_mark.y}; }
  Eigen::Vector2d block_mark() const { return {experimenter_config_.block_mark.x, experimenter_config_.block_mark.y}; }

  Protocol protocol_;
  SessionOptions options_;
  BehaviourParams behaviours_;  // the defaults, then the protocol's, then options_'s
  sim::ExperimenterConfig experimenter_config_;
  std::vector<sim::LabelledObject> objects_;
  std::vector<sim::BlockSpec> blocks_;
  std::vector<TrialRef> schedule_;
  std::size_t next_trial_ = 0;
  std::unique_ptr<SessionBinding> binding_;
  Robot* robot_ = nullptr;  // binding_'s
  std::deque<RecordedInteraction> ready_;
  std::vector<RecordedInteraction> pending_;  // the current attempt's interactions
  RgbdSample background_;
  SessionProgress progress_;
  int attempt_ = 0;
  std::uint64_t trial_seed_ = 0;

  // Worlds of their own (session_unit.h): how each trial's binding is made, and the session
  // clock and simulated seconds at the end of the last trial taken.
  bool own_worlds_ = false;
  SessionBindingSettings own_world_settings_;
  std::int64_t clock_ns_ = 0;
  double sim_seconds_ = 0;
  RobotTranscript unit_transcript_;          // a trial's transcript, before it is shifted
  RobotTranscript* transcript_ = nullptr;    // where set_context() writes the context
  std::unique_ptr<TrialWorkers> workers_;
};

}  // namespace grounded::hal
