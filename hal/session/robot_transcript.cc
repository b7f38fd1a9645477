#include "hal/session/robot_transcript.h"

#include <cmath>
#include <cstdio>
#include <optional>

namespace grounded::hal {
namespace {

// The bindings' hooks are protected; the recording wrappers forward to them unchanged (so the
// wrapped binding sees exactly the calls it would have seen) through member pointers named in
// these never-instantiated classes, where the hooks are public.
struct ArmHooks : Arm {
  using Arm::do_command_torques;
  using Arm::do_move_joints;
  using Arm::do_move_linear;
  using Arm::inverse_kinematics;
};
struct HandHooks : Hand {
  using Hand::do_grasp;
  using Hand::do_open;
};
struct RobotHooks : Robot {
  using Robot::advance_ns;
  using Robot::tick_ns;
};

using Values = std::vector<double>;

Values vec(const Eigen::VectorXd& v) { return Values(v.data(), v.data() + v.size()); }
Eigen::VectorXd vec(const Values& v, std::size_t from, std::size_t n) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) out[Eigen::Index(i)] = from + i < v.size() ? v[from + i] : 0.0;
  return out;
}
Values pose_values(const Eigen::Isometry3d& t) {
  Values v{t.translation().x(), t.translation().y(), t.translation().z()};
  const Eigen::Matrix3d r = t.linear();
  v.insert(v.end(), r.data(), r.data() + 9);
  return v;
}
Eigen::Isometry3d pose_from(const Values& v, std::size_t from = 0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (v.size() < from + 12) return t;
  t.translation() = Eigen::Vector3d(v[from], v[from + 1], v[from + 2]);
  t.linear() = Eigen::Map<const Eigen::Matrix3d>(v.data() + from + 3);
  return t;
}
Values concat(Values a, const Values& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
// SolveTarget's arguments: the target, then the posture the IK starts from when one was given.
Values solve_args(const Eigen::Isometry3d& target, const Eigen::VectorXd* posture) {
  return posture ? concat(pose_values(target), vec(*posture)) : pose_values(target);
}
Values seed_args(std::uint64_t seed) { return {double(seed >> 32), double(seed & 0xffffffffu)}; }
std::uint64_t seed_of(const Values& v) {
  return v.size() < 2 ? 0 : (std::uint64_t(v[0]) << 32) | std::uint64_t(v[1]);
}

// ---------------------------------------------------------------------------------------------
// Recording

class Recorder {
 public:
  Recorder(RobotTranscript* out, const Robot* robot) : out_(out), robot_(robot) {}
  void add(RobotEventKind kind, Values args = {}, Values answer = {}, std::string text = {},
           std::optional<std::int64_t> at = std::nullopt) const {
    RobotEvent e;
    e.kind = kind;
    e.time_ns = at ? *at : robot_->now_ns();
    const RobotEventContext& c = out_->context;
    e.object = c.object, e.block = c.block, e.behaviour = c.behaviour, e.trial = c.trial, e.attempt = c.attempt;
    e.text = std::move(text);
    e.args = std::move(args);
    e.answer = std::move(answer);
    out_->events.push_back(std::move(e));
  }

 private:
  RobotTranscript* out_;
  const Robot* robot_;
};

class RecordingArm final : public Arm {
 public:
  RecordingArm(Arm& inner, const Recorder& rec) : Arm(inner.limits()), inner_(inner), rec_(rec) {}
  JointState joint_state() const override {
    JointState s = inner_.joint_state();
    rec_.add(RobotEventKind::JointState, {}, concat(concat(concat({double(s.time_ns)}, vec(s.q)), vec(s.dq)), vec(s.tau)));
    return s;
  }
  Eigen::Isometry3d grasp_pose() const override {
    const Eigen::Isometry3d t = inner_.grasp_pose();
    rec_.add(RobotEventKind::GraspPose, {}, pose_values(t));
    return t;
  }
  bool at_target(double tolerance) const override {
    const bool at = inner_.at_target(tolerance);
    rec_.add(RobotEventKind::AtTarget, {tolerance}, {at ? 1.0 : 0.0});
    return at;
  }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target,
                                                    const Eigen::VectorXd* posture) const override {
    auto q = (inner_.*(&ArmHooks::inverse_kinematics))(target, posture);
    rec_.add(RobotEventKind::SolveTarget, solve_args(target, posture), q ? vec(*q) : Values{});
    return q;
  }
  void do_move_joints(const Eigen::VectorXd& q, double max_speed) override {
    rec_.add(RobotEventKind::MoveJoints, concat(vec(q), {max_speed}));
    (inner_.*(&ArmHooks::do_move_joints))(q, max_speed);
  }
  void do_move_linear(const Eigen::Isometry3d& target, double duration_s) override {
    rec_.add(RobotEventKind::MoveLinear, concat(pose_values(target), {duration_s}));
    (inner_.*(&ArmHooks::do_move_linear))(target, duration_s);
  }
  void do_command_torques(const Eigen::VectorXd& tau) override {
    rec_.add(RobotEventKind::Torques, vec(tau));
    (inner_.*(&ArmHooks::do_command_torques))(tau);
  }

 private:
  Arm& inner_;
  const Recorder& rec_;
};

class RecordingHand final : public Hand {
 public:
  RecordingHand(Hand& inner, const Recorder& rec) : Hand(inner.max_force()), inner_(inner), rec_(rec) {}
  bool settled() const override {
    const bool s = inner_.settled();
    rec_.add(RobotEventKind::HandSettled, {}, {s ? 1.0 : 0.0});
    return s;
  }
  bool grasp_succeeded() const override {
    const bool s = inner_.grasp_succeeded();
    rec_.add(RobotEventKind::GraspSucceeded, {}, {s ? 1.0 : 0.0});
    return s;
  }
  Eigen::VectorXd joint_positions() const override {
    Eigen::VectorXd q = inner_.joint_positions();
    rec_.add(RobotEventKind::HandJoints, {}, vec(q));
    return q;
  }

 protected:
  void do_open() override {
    rec_.add(RobotEventKind::HandOpen);
    (inner_.*(&HandHooks::do_open))();
  }
  void do_grasp(double force_limit_n) override {
    rec_.add(RobotEventKind::HandGrasp, {force_limit_n});
    (inner_.*(&HandHooks::do_grasp))(force_limit_n);
  }

 private:
  Hand& inner_;
  const Recorder& rec_;
};

double rate_of(const void* sensor, double hz) { return sensor ? hz : 0.0; }

class RecordingRobot final : public Robot {
 public:
  RecordingRobot(Robot& inner, RobotTranscript* out)
      : inner_(inner), rec_(out, &inner), arm_(inner.arm(), rec_), hand_(inner.hand(), rec_) {
    const JointLimits& l = inner.arm().limits();
    Values start{double(inner.now_ns()),
                 rate_of(inner.rgbd(), inner.rgbd() ? inner.rgbd()->rate_hz() : 0),
                 rate_of(inner.camera(0), inner.camera(0) ? inner.camera(0)->rate_hz() : 0),
                 rate_of(inner.camera(1), inner.camera(1) ? inner.camera(1)->rate_hz() : 0),
                 rate_of(inner.microphone(), inner.microphone() ? inner.microphone()->rate_hz() : 0),
                 inner.proprioception().rate_hz(),
                 inner.hand().max_force(),
                 double(l.dof())};
    for (const Eigen::VectorXd* v : {&l.lower, &l.upper, &l.max_velocity, &l.max_torque})
      start = concat(std::move(start), vec(*v));
    rec_.add(RobotEventKind::Start, {}, std::move(start));
  }
  Arm& arm() override { return arm_; }
  Hand& hand() override { return hand_; }
  Proprioception& proprioception() override { return inner_.proprioception(); }
  RgbdCamera* rgbd() override { return inner_.rgbd(); }
  Camera* camera(int index) override { return inner_.camera(index); }
  Microphone* microphone() override { return inner_.microphone(); }
  std::int64_t now_ns() const override { return inner_.now_ns(); }
  const Recorder& recorder() const { return rec_; }

 protected:
  void advance_ns(std::int64_t ns) override {
    const std::int64_t before = inner_.now_ns();
    (inner_.*(&RobotHooks::advance_ns))(ns);
    rec_.add(RobotEventKind::Wait, {double(ns)}, {double(inner_.now_ns())}, {}, before);
  }
  std::int64_t tick_ns() const override { return (inner_.*(&RobotHooks::tick_ns))(); }

 private:
  Robot& inner_;
  Recorder rec_;
  RecordingArm arm_;
  RecordingHand hand_;
};

class RecordingBinding final : public SessionBinding {
 public:
  RecordingBinding(std::unique_ptr<SessionBinding> inner, RobotTranscript* out)
      : SessionBinding(inner->name()), inner_(std::move(inner)), robot_(inner_->robot(), out) {}
  Robot& robot() override { return robot_; }
  void set_cameras_active(bool active) override {
    rec().add(RobotEventKind::Cameras, {active ? 1.0 : 0.0});
    inner_->set_cameras_active(active);
  }
  void reset_trial(const sim::ObjectSpec& object, const sim::BlockSpec& block, std::uint64_t seed) override {
    rec().add(RobotEventKind::ResetTrial, seed_args(seed), {}, object.name + "|" + block.name);
    inner_->reset_trial(object, block, seed);
  }
  void replace_block_if_off_table() override {
    rec().add(RobotEventKind::ReplaceBlock);
    inner_->replace_block_if_off_table();
  }
  bool grasp_assist_engaged_this_trial() const override {
    const bool g = inner_->grasp_assist_engaged_this_trial();
    rec().add(RobotEventKind::GraspAssist, {}, {g ? 1.0 : 0.0});
    return g;
  }
  std::optional<BindingTruth> truth() const override {
    auto t = inner_->truth();
    Values answer;
    if (t) {
      answer = concat({t->block_inside ? 1.0 : 0.0, t->block_off_table ? 1.0 : 0.0}, pose_values(t->object_pose));
      answer = concat(std::move(answer), vec(t->block_position));
    }
    rec().add(RobotEventKind::Truth, {}, std::move(answer));
    return t;
  }
  double simulated_seconds() const override {
    const double s = inner_->simulated_seconds();
    rec().add(RobotEventKind::SimulatedSeconds, {}, {s});
    return s;
  }
  std::string why_no_sensor() const override { return inner_->why_no_sensor(); }

 private:
  const Recorder& rec() const { return robot_.recorder(); }
  std::unique_ptr<SessionBinding> inner_;
  RecordingRobot robot_;
};

// ---------------------------------------------------------------------------------------------
// Replay

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Field names of a command's arguments, for the report.
std::string arg_name(RobotEventKind kind, std::size_t i, std::size_t n) {
  static const char* pose[] = {"target.x", "target.y", "target.z"};
  switch (kind) {
    case RobotEventKind::Wait: return "duration_s";
    case RobotEventKind::MoveJoints: return i + 1 == n ? "max_speed" : "q" + std::to_string(i + 1);
    case RobotEventKind::SolveTarget:
    case RobotEventKind::MoveLinear:
      if (kind == RobotEventKind::MoveLinear && i == 12) return "duration_s";
      if (kind == RobotEventKind::SolveTarget && i >= 12) return "posture" + std::to_string(i - 11);
      return i < 3 ? pose[i] : "target.R[" + std::to_string((i - 3) % 3) + "," + std::to_string((i - 3) / 3) + "]";
    case RobotEventKind::Torques: return "tau" + std::to_string(i + 1);
    case RobotEventKind::HandGrasp: return "force_limit_n";
    case RobotEventKind::Cameras: return "active";
    case RobotEventKind::AtTarget: return "tolerance";
    case RobotEventKind::ResetTrial: return "seed";
    default: return "arg" + std::to_string(i);
  }
}

class Replayer {
 public:
  Replayer(std::vector<RobotEvent> recorded, const RobotTranscript* context, ReplayTolerance tolerance)
      : recorded_(std::move(recorded)), context_(context), tolerance_(tolerance) {
    if (recorded_.empty() || recorded_[0].kind != RobotEventKind::Start || recorded_[0].answer.size() < 8)
      throw std::invalid_argument("the recorded commands do not start with the robot's start record");
    now_ = std::int64_t(recorded_[0].answer[0]);
    next_ = 1;
    for (const auto& e : recorded_) total_commands_ += is_command(e.kind) ? 1 : 0;
  }
  const RobotEvent& start() const { return recorded_[0]; }
  std::int64_t now() const { return now_; }
  void set_now(std::int64_t ns) { now_ = ns; }

  // The next recorded event, which must be `kind` with these args (and text); else the divergence.
  const RobotEvent& expect(RobotEventKind kind, const Values& args = {}, const std::string& text = {}) {
    RobotEvent now = current(kind, args, text);
    ReplayDivergence::Details d;
    d.index = next_;
    d.commands_before = commands_;
    d.recorded_commands = total_commands_;
    d.now = now;
    if (next_ >= recorded_.size()) {
      d.recorded_missing = true;
      d.field = "kind";
      d.recorded_value = "(none: the recording ends)";
      d.now_value = robot_event_name(kind);
      d.tolerance = "exact";
      throw ReplayDivergence(std::move(d));
    }
    const RobotEvent& r = recorded_[next_];
    d.recorded = r;
    auto diverge = [&](std::string field, std::string rec, std::string cur, std::string tol) {
      d.field = std::move(field);
      d.recorded_value = std::move(rec);
      d.now_value = std::move(cur);
      d.tolerance = std::move(tol);
      throw ReplayDivergence(std::move(d));
    };
    if (r.kind != kind) diverge("kind", robot_event_name(r.kind), robot_event_name(kind), "exact");
    if (r.text != text) diverge("object|block", r.text, text, "exact");
    if (kind == RobotEventKind::ResetTrial) {
      if (seed_of(r.args) != seed_of(args))
        diverge("seed", std::to_string(seed_of(r.args)), std::to_string(seed_of(args)), "exact");
    } else {
      if (r.args.size() != args.size())
        diverge("values", std::to_string(r.args.size()) + " values", std::to_string(args.size()) + " values", "exact");
      for (std::size_t i = 0; i < args.size(); ++i) {
        const bool wait = kind == RobotEventKind::Wait;
        const double tol = wait ? double(tolerance_.wait_ns) : tolerance_.value;
        const bool same = std::isnan(r.args[i]) ? std::isnan(args[i]) : std::abs(r.args[i] - args[i]) <= tol;
        if (!same)
          diverge(arg_name(kind, i, args.size()), number(wait ? r.args[i] * 1e-9 : r.args[i]),
                  number(wait ? args[i] * 1e-9 : args[i]), wait ? number(tol * 1e-9) + " s" : number(tol));
      }
    }
    ++next_;
    commands_ += is_command(kind) ? 1 : 0;
    return r;
  }

  void finish() const {
    if (next_ >= recorded_.size()) return;
    ReplayDivergence::Details d;
    d.index = next_;
    d.commands_before = commands_;
    d.recorded_commands = total_commands_;
    d.recorded = recorded_[next_];
    d.now_missing = true;
    d.field = "kind";
    d.recorded_value = robot_event_name(recorded_[next_].kind);
    d.now_value = "(none: the replay's session ended)";
    d.tolerance = "exact";
    throw ReplayDivergence(std::move(d));
  }

 private:
  RobotEvent current(RobotEventKind kind, const Values& args, const std::string& text) const {
    RobotEvent e;
    e.kind = kind;
    e.time_ns = now_;
    if (context_) {
      const RobotEventContext& c = context_->context;
      e.object = c.object, e.block = c.block, e.behaviour = c.behaviour, e.trial = c.trial, e.attempt = c.attempt;
    }
    e.text = text;
    e.args = args;
    return e;
  }

  std::vector<RobotEvent> recorded_;
  const RobotTranscript* context_;
  ReplayTolerance tolerance_;
  std::size_t next_ = 0;
  std::size_t commands_ = 0, total_commands_ = 0;
  std::int64_t now_ = 0;
};

JointLimits limits_of(const RobotEvent& start) {
  const Values& a = start.answer;
  const auto dof = std::size_t(a[7]);
  if (a.size() < 8 + 4 * dof) throw std::invalid_argument("the recorded start record is too short for its joints");
  JointLimits l;
  for (std::size_t j = 0; j < dof; ++j) l.names.push_back("j" + std::to_string(j + 1));
  l.lower = vec(a, 8, dof);
  l.upper = vec(a, 8 + dof, dof);
  l.max_velocity = vec(a, 8 + 2 * dof, dof);
  l.max_torque = vec(a, 8 + 3 * dof, dof);
  return l;
}

class ReplayArm final : public Arm {
 public:
  ReplayArm(Replayer& r) : Arm(limits_of(r.start())), r_(r) {}
  JointState joint_state() const override {
    const Values& a = r_.expect(RobotEventKind::JointState).answer;
    const auto n = std::size_t(dof());
    JointState s;
    s.time_ns = a.empty() ? 0 : std::int64_t(a[0]);
    s.q = vec(a, 1, n);
    s.dq = vec(a, 1 + n, n);
    s.tau = vec(a, 1 + 2 * n, n);
    return s;
  }
  Eigen::Isometry3d grasp_pose() const override { return pose_from(r_.expect(RobotEventKind::GraspPose).answer); }
  bool at_target(double tolerance) const override {
    const Values& a = r_.expect(RobotEventKind::AtTarget, {tolerance}).answer;
    return !a.empty() && a[0] != 0;
  }

 protected:
  std::optional<Eigen::VectorXd> inverse_kinematics(const Eigen::Isometry3d& target,
                                                    const Eigen::VectorXd* posture) const override {
    const Values& a = r_.expect(RobotEventKind::SolveTarget, solve_args(target, posture)).answer;
    if (a.empty()) return std::nullopt;
    return vec(a, 0, a.size());
  }
  void do_move_joints(const Eigen::VectorXd& q, double max_speed) override {
    r_.expect(RobotEventKind::MoveJoints, concat(vec(q), {max_speed}));
  }
  void do_move_linear(const Eigen::Isometry3d& target, double duration_s) override {
    r_.expect(RobotEventKind::MoveLinear, concat(pose_values(target), {duration_s}));
  }
  void do_command_torques(const Eigen::VectorXd& tau) override { r_.expect(RobotEventKind::Torques, vec(tau)); }

 private:
  Replayer& r_;
};

class ReplayHand final : public Hand {
 public:
  ReplayHand(Replayer& r) : Hand(r.start().answer[6]), r_(r) {}
  bool settled() const override { return flag(RobotEventKind::HandSettled); }
  bool grasp_succeeded() const override { return flag(RobotEventKind::GraspSucceeded); }
  Eigen::VectorXd joint_positions() const override {
    const Values& a = r_.expect(RobotEventKind::HandJoints).answer;
    return vec(a, 0, a.size());
  }

 protected:
  void do_open() override { r_.expect(RobotEventKind::HandOpen); }
  void do_grasp(double force_limit_n) override { r_.expect(RobotEventKind::HandGrasp, {force_limit_n}); }

 private:
  bool flag(RobotEventKind kind) const {
    const Values& a = r_.expect(kind).answer;
    return !a.empty() && a[0] != 0;
  }
  Replayer& r_;
};

// When a sample is complete: its time, or an audio block's last sample (a block is stamped with
// its first sample, which can precede the behaviour that records it).
std::int64_t arrival(const AudioBlock& b) {
  return b.samples.empty() || b.sample_rate <= 0
             ? b.time_ns
             : b.time_ns + std::int64_t(b.samples.size() - 1) * 1000000000LL / b.sample_rate;
}
template <typename T>
std::int64_t arrival(const T& sample) {
  return sample.time_ns;
}

// A sensor that serves recorded samples once the replay's clock has passed them (arrival()).
template <typename Base, typename T>
class ReplaySensor final : public Base {
 public:
  ReplaySensor(std::vector<T> samples, double rate_hz) : Base(rate_hz), samples_(std::move(samples)) {}
  std::vector<T> drain() override {
    std::vector<T> out(std::make_move_iterator(ready_.begin()), std::make_move_iterator(ready_.end()));
    ready_.clear();
    return out;
  }
  std::uint64_t dropped() const override { return 0; }
  void advance_to(std::int64_t now_ns) {
    while (next_ < samples_.size() && arrival(samples_[next_]) <= now_ns) ready_.push_back(std::move(samples_[next_++]));
  }

 private:
  std::vector<T> samples_;
  std::size_t next_ = 0;
  std::vector<T> ready_;
};

class ReplayRobot final : public Robot {
 public:
  ReplayRobot(Replayer& r, ReplaySensorStreams sensors) : r_(r), arm_(r), hand_(r) {
    const Values& a = r.start().answer;
    if (a[1] > 0) rgbd_ = std::make_unique<ReplaySensor<RgbdCamera, RgbdSample>>(std::move(sensors.rgbd), a[1]);
    if (a[2] > 0) camera0_ = std::make_unique<ReplaySensor<Camera, ImageSample>>(std::move(sensors.camera), a[2]);
    if (a[3] > 0) camera1_ = std::make_unique<ReplaySensor<Camera, ImageSample>>(std::vector<ImageSample>{}, a[3]);
    if (a[4] > 0) microphone_ = std::make_unique<ReplaySensor<Microphone, AudioBlock>>(std::move(sensors.audio), a[4]);
    proprio_ = std::make_unique<ReplaySensor<Proprioception, ProprioSample>>(std::move(sensors.proprio), a[5]);
    feed();
  }
  Arm& arm() override { return arm_; }
  Hand& hand() override { return hand_; }
  Proprioception& proprioception() override { return *proprio_; }
  RgbdCamera* rgbd() override { return rgbd_.get(); }
  Camera* camera(int index) override { return index == 0 ? camera0_.get() : index == 1 ? camera1_.get() : nullptr; }
  Microphone* microphone() override { return microphone_.get(); }
  std::int64_t now_ns() const override { return r_.now(); }

 protected:
  void advance_ns(std::int64_t ns) override {
    const Values& a = r_.expect(RobotEventKind::Wait, {double(ns)}).answer;
    r_.set_now(a.empty() ? r_.now() + ns : std::int64_t(a[0]));
    feed();
  }
  std::int64_t tick_ns() const override { return 1000000; }

 private:
  void feed() {
    const std::int64_t now = r_.now();
    if (rgbd_) rgbd_->advance_to(now);
    if (camera0_) camera0_->advance_to(now);
    if (microphone_) microphone_->advance_to(now);
    proprio_->advance_to(now);
  }
  Replayer& r_;
  ReplayArm arm_;
  ReplayHand hand_;
  std::unique_ptr<ReplaySensor<RgbdCamera, RgbdSample>> rgbd_;
  std::unique_ptr<ReplaySensor<Camera, ImageSample>> camera0_, camera1_;
  std::unique_ptr<ReplaySensor<Microphone, AudioBlock>> microphone_;
  std::unique_ptr<ReplaySensor<Proprioception, ProprioSample>> proprio_;
};

class ReplayBinding final : public SessionBinding {
 public:
  ReplayBinding(std::vector<RobotEvent> recorded, ReplaySensorStreams sensors, const RobotTranscript* context,
                ReplayTolerance tolerance)
      : SessionBinding("replay"), r_(std::move(recorded), context, tolerance), robot_(r_, std::move(sensors)) {}
  Robot& robot() override { return robot_; }
  void set_cameras_active(bool active) override { r_.expect(RobotEventKind::Cameras, {active ? 1.0 : 0.0}); }
  void reset_trial(const sim::ObjectSpec& object, const sim::BlockSpec& block, std::uint64_t seed) override {
    r_.expect(RobotEventKind::ResetTrial, seed_args(seed), object.name + "|" + block.name);
  }
  void replace_block_if_off_table() override { r_.expect(RobotEventKind::ReplaceBlock); }
  bool grasp_assist_engaged_this_trial() const override {
    const Values& a = r_.expect(RobotEventKind::GraspAssist).answer;
    return !a.empty() && a[0] != 0;
  }
  std::optional<BindingTruth> truth() const override {
    const Values& a = r_.expect(RobotEventKind::Truth).answer;
    if (a.size() < 17) return std::nullopt;
    BindingTruth t;
    t.block_inside = a[0] != 0;
    t.block_off_table = a[1] != 0;
    t.object_pose = pose_from(a, 2);
    t.block_position = Eigen::Vector3d(a[14], a[15], a[16]);
    return t;
  }
  double simulated_seconds() const override {
    const Values& a = r_.expect(RobotEventKind::SimulatedSeconds).answer;
    return a.empty() ? 0.0 : a[0];
  }
  std::string why_no_sensor() const override { return "the recording has none"; }
  void finish() const { r_.finish(); }

 private:
  mutable Replayer r_;
  ReplayRobot robot_;
};

std::string context_text(const RobotEvent& e) {
  std::string s;
  if (e.trial >= 0) s += "trial " + std::to_string(e.trial) + " of " + e.object + " (" + e.block + "), ";
  if (e.attempt > 0) s += "attempt " + std::to_string(e.attempt + 1) + ", ";
  s += "behaviour " + (e.behaviour.empty() ? std::string("(none)") : e.behaviour);
  s += ", session time " + number(double(e.time_ns) * 1e-9) + " s";
  return s;
}

}  // namespace

const char* robot_event_name(RobotEventKind kind) {
  static const char* names[kRobotEventKinds] = {
      "start",      "reset_trial", "cameras",     "replace_block", "wait",           "move_joints",  "solve_target",
      "move_linear", "torques",    "hand_open",   "hand_grasp",    "joint_state",    "grasp_pose",   "at_target",
      "hand_settled", "grasp_succeeded", "hand_joints", "grasp_assist", "truth", "simulated_seconds"};
  const int k = int(kind);
  return k >= 0 && k < kRobotEventKinds ? names[k] : "?";
}

bool is_command(RobotEventKind kind) { return int(kind) >= 1 && int(kind) <= 10; }

ReplayDivergence::ReplayDivergence(Details d) : std::runtime_error(describe(d)), details_(std::move(d)) {}

std::string describe(const ReplayDivergence::Details& d) {
  const std::string of = " of " + std::to_string(d.recorded_commands);
  if (d.recorded_missing)
    return "the replay issued " + std::string(robot_event_name(d.now.kind)) + " (" + context_text(d.now) +
           ") after the recording's last command (" + std::to_string(d.recorded_commands) + " recorded)";
  if (d.now_missing)
    return "the replay's session ended after command " + std::to_string(d.commands_before) + of +
           "; the recording goes on with " + robot_event_name(d.recorded.kind) + " (" + context_text(d.recorded) + ")";
  // A query that differs in kind means the replay issued another command before it.
  const std::string where = is_command(d.recorded.kind)
                                ? "command " + std::to_string(d.commands_before + 1) + of
                                : std::string("the ") + robot_event_name(d.recorded.kind) + " query after command " +
                                      std::to_string(d.commands_before) + of;
  const std::string s = where + " (" + context_text(d.recorded) + "): ";
  if (d.field == "kind")
    return s + "the recording has " + d.recorded_value + ", the replay issued " + d.now_value + " (" +
           context_text(d.now) + ")";
  return s + robot_event_name(d.recorded.kind) + " " + d.field + ": recorded " + d.recorded_value + ", now " +
         d.now_value + " (tolerance " + d.tolerance + ")";
}

std::unique_ptr<SessionBinding> make_recording_binding(std::unique_ptr<SessionBinding> inner, RobotTranscript* transcript) {
  return std::make_unique<RecordingBinding>(std::move(inner), transcript);
}

std::unique_ptr<SessionBinding> make_replay_binding(std::vector<RobotEvent> recorded, ReplaySensorStreams sensors,
                                                    const RobotTranscript* context, ReplayTolerance tolerance) {
  return std::make_unique<ReplayBinding>(std::move(recorded), std::move(sensors), context, tolerance);
}

void finish_replay(SessionBinding& replay_binding) {
  if (auto* r = dynamic_cast<ReplayBinding*>(&replay_binding)) r->finish();
}

}  // namespace grounded::hal
