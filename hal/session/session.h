// Runs a Protocol on the sim binding (issue 6): for every trial the experimenter resets the object
// and the block, the behaviours run in sequence, and each recorded behaviour becomes one
// RecordedInteraction with the samples of the sensors the protocol names, cut to the behaviour's
// span on the session clock. The engine's hal.Session node turns them into packets.
//
// Order: round robin (trial 0 with every object, then trial 1 with every object, ...; chapter 5)
// or object by object. Every object is tried with every block. A trial whose grasp fails (block
// or object) is repeated with a fresh seed, at most Protocol::grasp_retries times; interactions
// are released only when their trial completes, so a failed attempt leaves nothing behind. A
// trial that still fails is skipped (SessionProgress::skipped) and the session goes on.
//
// Knowledge: behaviours get the experimenter's marks and the object's size and colour from the
// object-set file (what the person running the thesis's robot knew), never the world's state.
// Ground truth (block inside at the end of the behaviour, the object's label) is filled into the
// separate `truth` fields for evaluation only.
//
// Determinism: the trial seed is SplitMix64 of (session seed, object, block, trial, attempt);
// everything is simulated time; same protocol and seed give the same interactions, bit for bit.
// Cameras render only while a behaviour records rgbd or camera. Not thread-safe.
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

struct SessionOptions {
  std::uint64_t seed = 1;
  int trials = -1;                 // >= 0 overrides Protocol::trials
  bool sensor_noise = true;        // depth/pixel noise and room noise
  sim::WorldConfig world;          // base physics settings; seed and grasp_assist are the session's
  std::string binding = "sim";     // "sim", "wam:emulated", "wam:IF" (make_session_binding)
  OperatorPrompt operator_prompt;  // wam:IF: how the operator is asked to set a trial up
  wam::VirtualCanBus::Monitor wam_bus_monitor;  // wam:emulated: sees every frame on the bus (tests)
  BehaviourParams behaviours;      // the behaviours' options (defaults: the thesis's values)
  // Set: every command given to the binding and every answer read from it is appended here,
  // tagged with the trial and behaviour (robot_transcript.h); the binding sees the same calls.
  RobotTranscript* transcript = nullptr;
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
  std::vector<std::string> skipped;  // trials given up after Protocol::grasp_retries failed grasps
  double sim_seconds = 0;
};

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
  SessionBinding& binding() { return *binding_; }

 private:
  struct TrialRef { int object = 0, block = 0; std::int64_t trial = 0; };
  bool run_trial(const TrialRef& t);  // false: a grasp failed (attempt to be repeated)
  void run_step(const ProtocolStep& step, const TrialRef& t, std::uint64_t seed, bool& grasp_ok, bool whole_trial_cameras);
  RecordedInteraction collect(const ProtocolStep& step, const TrialRef& t, std::int64_t start_ns);
  void discard_buffers();
  void set_context(const TrialRef& t, const std::string& behaviour);  // of options_.transcript
  void start(std::unique_ptr<SessionBinding> binding);
  void check_sensors() const;

  // The experimenter's marks: where they put the object and the block, which is all the
  // behaviours may know of where things are (never the world's poses).
  Eigen::Vector2d object_mark() const { return {experimenter_config_.object_mark.x, experimenter_config_.object_mark.y}; }
  Eigen::Vector2d block_mark() const { return {experimenter_config_.block_mark.x, experimenter_config_.block_mark.y}; }

  Protocol protocol_;
  SessionOptions options_;
  sim::ExperimenterConfig experimenter_config_;
  std::vector<sim::LabelledObject> objects_;
  std::vector<sim::BlockSpec> blocks_;
  std::vector<TrialRef> schedule_;
  std::size_t next_trial_ = 0;
  std::vector<bool> looked_;
  std::unique_ptr<SessionBinding> binding_;
  Robot* robot_ = nullptr;  // binding_'s
  std::deque<RecordedInteraction> ready_;
  std::vector<RecordedInteraction> pending_;  // the current attempt's interactions
  RgbdSample background_;
  SessionProgress progress_;
  int attempt_ = 0;
  std::uint64_t trial_seed_ = 0;
  bool trial_has_grasp_assist_ = false;
};

}  // namespace grounded::hal
