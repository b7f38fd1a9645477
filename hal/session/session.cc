#include "hal/session/session.h"

#include <algorithm>
#include <stdexcept>

#include "hal/behaviours/block_behaviours.h"
#include "hal/behaviours/object_behaviours.h"
#include "hal/behaviours/push_wave.h"
#include "hal/session/session_unit.h"
#include "hal/session/trial_workers.h"
#include "sim/render/counter_rng.h"
#include "sim/render/demo_scene.h"  // look_at
#include "sim/world/experimenter.h"

namespace grounded::hal {
namespace {

// Mixes one part of a trial's identity into its seed (SplitMix64's output function).
std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return sim::mix64(h + 0x9E3779B97F4A7C15ull * v); }

}  // namespace

std::vector<sim::LabelledObject> session_objects(const Protocol& p) {
  auto all = names_a_file(p.object_set) ? sim::load_object_set(p.object_set) : sim::load_shipped_object_set(p.object_set);
  if (p.objects.empty()) return all;
  std::vector<sim::LabelledObject> out;
  for (const auto& name : p.objects) {
    try {
      out.push_back(sim::find_object(all, name));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(protocol_where(p, p.select_line, p.select_line > 0 ? "select" : kObjectsSubsetField) +
                                  e.what() + " '" + p.object_set + "'");
    }
  }
  return out;
}

std::vector<sim::BlockSpec> session_blocks(const Protocol& p) {
  const auto shipped = sim::load_shipped_blocks();
  std::vector<sim::BlockSpec> out;
  for (const auto& b : p.blocks) {
    try {
      out.push_back(sim::find_block(shipped, b));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(protocol_where(p, p.blocks_line, p.blocks_line > 0 ? "blocks" : kBlocksSubsetField) + e.what());
    }
  }
  return out;
}

Session::Session(Protocol protocol, SessionOptions options) : Session(std::move(protocol), std::move(options), nullptr) {}

Session::Session(Protocol protocol, SessionOptions options, std::unique_ptr<SessionBinding> binding)
    : protocol_(std::move(protocol)), options_(std::move(options)) {
  if (options_.trials >= 0) protocol_.trials = options_.trials;
  check_grasp_steps(protocol_);
  std::vector<std::string> assignments = protocol_.behaviour_params;
  assignments.insert(assignments.end(), options_.behaviour_params.begin(), options_.behaviour_params.end());
  behaviours_ = behaviour_params(assignments);
  objects_ = session_objects(protocol_);
  blocks_ = session_blocks(protocol_);
  const int n_obj = static_cast<int>(objects_.size()), n_blk = static_cast<int>(blocks_.size());
  auto add = [&](int o, int b, std::int64_t t) { schedule_.push_back({o, b, t, false}); };
  if (protocol_.order == TrialOrder::RoundRobin) {
    for (std::int64_t t = 0; t < protocol_.trials; ++t)
      for (int o = 0; o < n_obj; ++o)
        for (int b = 0; b < n_blk; ++b) add(o, b, t);
  } else {
    for (int o = 0; o < n_obj; ++o)
      for (int b = 0; b < n_blk; ++b)
        for (std::int64_t t = 0; t < protocol_.trials; ++t) add(o, b, t);
  }
  if (protocol_.look_first) {  // at each object's first trial
    std::vector<bool> looks(objects_.size(), false);
    for (TrialRef& t : schedule_)
      if (!looks[t.object]) t.look = looks[t.object] = true;
  }
  progress_.trials_total = static_cast<std::int64_t>(schedule_.size());
  start(std::move(binding));
}

void Session::start(std::unique_ptr<SessionBinding> binding) {
  if (!binding) {
    SessionBindingSettings s;
    s.seed = options_.seed;
    s.sensor_noise = options_.sensor_noise;
    s.grasp_assist = protocol_.grasp_assist;
    s.world = options_.world;
    s.experimenter = experimenter_config_;
    if (protocol_.zcam) {
      try {
        s.zcam_pose = sim::look_at(protocol_.zcam->eye, protocol_.zcam->look_at);
      } catch (const std::invalid_argument& e) {  // a mount built in code (a file's is checked on load)
        throw std::invalid_argument(protocol_where(protocol_, protocol_.zcam_line, "zcam") + e.what());
      }
    }
    s.zcam = protocol_records(protocol_, SensorKind::Rgbd);
    s.head_cameras = protocol_records(protocol_, SensorKind::Camera);
    s.operator_prompt = options_.operator_prompt;
    s.robot_log = options_.robot_log;
    s.wam_bus_monitor = options_.wam_bus_monitor;
    binding = make_session_binding(options_.binding, s);
    own_worlds_ = options_.binding == "sim";
    own_world_settings_ = s;
  }
  if (options_.transcript) {
    options_.transcript->context = {"", "", "start", -1, 0};
    binding = make_recording_binding(std::move(binding), options_.transcript);
  }
  binding_ = std::move(binding);
  robot_ = &binding_->robot();
  transcript_ = options_.transcript;
  check_sensors();
  // The empty table, before the experimenter puts anything on it.
  robot_->wait(0.06);
  if (auto* cam = robot_->rgbd()) {
    auto frames = cam->drain();
    if (!frames.empty()) background_ = std::move(frames.back());
  }
  discard_buffers();
  if (own_worlds_) {
    clock_ns_ = robot_->now_ns();
    sim_seconds_ = double(clock_ns_) * 1e-9;  // not asked of the binding: a transcript would record the query
    // Forked now, before any packet leaves the session, while no other thread can be inside the
    // simulation's code (trial_workers.h).
    const int n = int(std::min<std::size_t>(std::size_t(std::max(options_.workers, 1)), schedule_.size()));
    if (n > 1) workers_ = std::make_unique<TrialWorkers>(n, schedule_.size(), [this](std::size_t u) { return run_own_world_unit(u); });
  }
}

int Session::workers() const { return workers_ ? workers_->size() : 0; }

// Every sensor the protocol records must exist on the binding, before anything moves.
void Session::check_sensors() const {
  auto has = [&](SensorKind k) {
    switch (k) {
      case SensorKind::Rgbd: return robot_->rgbd() != nullptr;
      case SensorKind::Camera: return robot_->camera(0) != nullptr;
      case SensorKind::Audio: return robot_->microphone() != nullptr;
      case SensorKind::Proprio: return true;
    }
    return true;
  };
  auto refuse = [&](int line, const std::string& field, const std::string& behaviour, SensorKind k) {
    throw std::invalid_argument(protocol_where(protocol_, line, field) + "'" + behaviour + "' records " +
                                sensor_kind_name(k) + ", but the " + binding_->name() + " binding has no " +
                                sensor_kind_name(k) + " sensor: " + binding_->why_no_sensor());
  };
  for (std::size_t i = 0; i < protocol_.sequence.size(); ++i)
    for (SensorKind k : protocol_.sequence[i].record)
      if (!has(k)) refuse(protocol_.sequence[i].line, "sequence[" + std::to_string(i) + "]", protocol_.sequence[i].behaviour, k);
  for (SensorKind k : protocol_.record_trial)
    if (!has(k)) refuse(protocol_.record_trial_line, "record_trial", "trial", k);
  if (protocol_.look_first && !has(SensorKind::Rgbd))
    refuse(protocol_.look_first_line, "look_first (the still frame of each object; set look_first: false)", "look",
           SensorKind::Rgbd);
}

Session::~Session() = default;

void Session::discard_buffers() {
  robot_->proprioception().drain();
  if (auto* c = robot_->rgbd()) c->drain();
  for (int i = 0; i < 2; ++i)
    if (auto* c = robot_->camera(i)) c->drain();
  if (auto* m = robot_->microphone()) m->drain();
}

bool Session::next(RecordedInteraction& out) {
  while (ready_.empty()) {
    if (next_trial_ >= schedule_.size()) return false;
    if (workers_) {
      UnitResult r;
      try {
        r = workers_->take(next_trial_);
      } catch (const std::runtime_error& e) {  // the worker died or wrote nonsense: say which trial
        throw std::runtime_error("trial " + trial_name(schedule_[next_trial_]) + ": " + e.what());
      }
      take_unit(std::move(r));
    } else if (own_worlds_) take_unit(run_own_world_unit(next_trial_));
    else take_unit(run_unit(schedule_[next_trial_]));
  }
  out = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

void Session::take_unit(UnitResult r) {
  if (own_worlds_) {
    shift_clock(r, clock_ns_, sim_seconds_);
    clock_ns_ += r.end_ns;
    sim_seconds_ += r.sim_seconds;
    if (options_.transcript)
      std::move(r.events.begin(), r.events.end(), std::back_inserter(options_.transcript->events));
  }
  rethrow_unit_error(r);
  progress_.failed_attempts += r.failed_attempts;
  if (!r.skipped.empty()) {
    progress_.skipped.push_back(std::move(r.skipped));
  } else {
    ++progress_.trials_done;
    // Each interaction says whether the assist had engaged in its trial by the interaction's end.
    const auto assisted = [](const RecordedInteraction& x) { return x.grasp_assist_engaged; };
    if (std::any_of(r.interactions.begin(), r.interactions.end(), assisted)) ++progress_.assisted_trials;
  }
  progress_.sim_seconds = own_worlds_ ? sim_seconds_ : r.sim_seconds;
  for (auto& x : r.interactions) ready_.push_back(std::move(x));
  ++next_trial_;
}

std::string Session::trial_name(const TrialRef& t) const {
  return objects_[t.object].spec.name + "/" + std::to_string(t.trial) + " (" + blocks_[t.block].name + ")";
}

std::uint64_t Session::trial_seed(const TrialRef& t, int attempt) const {
  return mix(mix(mix(mix(options_.seed, t.object), t.block), t.trial), attempt);
}

UnitResult Session::run_own_world_unit(std::size_t u) {
  UnitResult r;
  try {
    SessionBindingSettings s = own_world_settings_;
    // Its own world and sensor noise: seeded from the trial's identity (the attempts' seeds are
    // 0, 1, 2, ...; this one is past any attempt count).
    s.seed = trial_seed(schedule_[u], -1);
    std::unique_ptr<SessionBinding> b = make_session_binding(options_.binding, s);
    if (options_.transcript) {
      unit_transcript_ = RobotTranscript{};
      b = make_recording_binding(std::move(b), &unit_transcript_);
      unit_transcript_.events.clear();  // its Start: the session's is the one it began with
      transcript_ = &unit_transcript_;
    }
    binding_ = std::move(b);
    robot_ = &binding_->robot();
    r = run_unit(schedule_[u]);
  } catch (const std::invalid_argument& e) {
    r.error = UnitResult::Error::InvalidArgument, r.error_message = e.what();
  } catch (const std::exception& e) {
    r.error = UnitResult::Error::Runtime, r.error_message = e.what();
  }
  if (options_.transcript) r.events = std::move(unit_transcript_.events);
  return r;
}

UnitResult Session::run_unit(const TrialRef& t) {
  UnitResult r;
  std::vector<RecordedInteraction> look;
  for (attempt_ = 0;; ++attempt_) {
    const bool ok = run_trial(t, look);
    if (ok) {
      r.interactions = std::move(look);
      std::move(pending_.begin(), pending_.end(), std::back_inserter(r.interactions));
      break;
    }
    ++r.failed_attempts;
    pending_.clear();
    if (attempt_ >= protocol_.grasp_retries) {
      // Given up: the trial is left out (nothing of it but its look is emitted) and the session
      // goes on, so one object the hand cannot hold does not cost the whole run; it is counted and named.
      r.interactions = std::move(look);
      r.skipped = trial_name(t);
      break;
    }
  }
  pending_.clear();
  attempt_ = 0;
  r.sim_seconds = binding_->simulated_seconds();
  r.end_ns = robot_->now_ns();
  return r;
}

bool Session::run_trial(const TrialRef& t, std::vector<RecordedInteraction>& look) {
  const auto& object = objects_[t.object].spec;
  trial_seed_ = trial_seed(t, attempt_);
  set_context(t, "reset");
  binding_->reset_trial(object, blocks_[t.block], trial_seed_);
  binding_->set_cameras_active(false);
  discard_buffers();
  if (t.look && look.empty()) {
    // A still frame of the object on the table, the arm at its ready pose, for visual models:
    // taken once, before anything moved, so a failed grasp later in the attempt leaves it valid.
    const ProtocolStep step{"look", {SensorKind::Rgbd}};
    bool ok = true;
    run_step(step, t, trial_seed_, ok, false);
    look.push_back(std::move(pending_.back()));
    pending_.pop_back();
  }
  const bool whole = !protocol_.record_trial.empty();
  const ProtocolStep trial_step{"trial", protocol_.record_trial};
  const bool trial_cameras = trial_step.records(SensorKind::Rgbd) || trial_step.records(SensorKind::Camera);
  const std::int64_t start = robot_->now_ns();
  if (whole) discard_buffers();
  for (const ProtocolStep& step : protocol_.sequence) {
    bool grasp_ok = true;
    run_step(step, t, trial_seed_, grasp_ok, whole ? trial_cameras : false);
    if (!grasp_ok) return false;
    if (protocol_.replace_block) binding_->replace_block_if_off_table();
  }
  if (whole) pending_.push_back(collect(trial_step, t, start));
  binding_->set_cameras_active(false);
  return true;
}

void Session::run_step(const ProtocolStep& step, const TrialRef& t, std::uint64_t seed, bool& grasp_ok,
                       bool whole_trial_cameras) {
  const auto& object = objects_[t.object].spec;
  set_context(t, step.behaviour);
  const BehaviourParams& bp = behaviours_;
  const bool cameras = step.records(SensorKind::Rgbd) || step.records(SensorKind::Camera);
  binding_->set_cameras_active(cameras || whole_trial_cameras);
  // A recorded step starts from empty buffers; in a whole-trial recording they keep filling.
  if (!step.record.empty()) discard_buffers();
  const std::int64_t start = robot_->now_ns();
  const std::string& b = step.behaviour;
  if (b == "grasp_block") {
    grasp_ok = grasp_block(*robot_, block_mark(), bp.grasp_block).grasped;
  } else if (b == "position_above") {
    PositionAboveOptions o = bp.position_above;
    o.seed = seed;
    position_above(*robot_, object_mark(), drop_points(protocol_.drop_points, object), o);
  } else if (b == "drop_block") {
    drop_block(*robot_, bp.drop_block);
  } else if (b == "push") {
    push(*robot_, object_mark(), std::max(object.top.x(), object.bottom.x()), draw_push_direction(seed), bp.push);
  } else if (b == "reach_object") {
    reach_object(*robot_, object_mark(), grasp_width(object), object.height, bp.grasp_object);
  } else if (b == "grasp_object") {
    close_on_object(*robot_, bp.grasp_object);
  } else if (b == "lift_object") {
    grasp_ok = lift_object(*robot_, object_mark(), grasp_width(object), object.height, bp.grasp_object).grasped;
  } else if (b == "move_right") {
    move_right(*robot_, bp.move_right);
  } else if (b == "shake") {
    shake(*robot_, bp.shake);
  } else if (b == "flip") {
    flip(*robot_, bp.flip);
  } else if (b == "drop_object") {
    drop_object(*robot_, bp.drop_object);
  } else if (b == "wave") {
    wave(*robot_, bp.wave);
  } else if (b == "look") {
    robot_->wait(0.05);
  } else {
    throw std::invalid_argument("unknown behaviour '" + b + "'");
  }
  if (step.record.empty()) return;
  pending_.push_back(collect(step, t, start));
  // The look is one still frame (look_first's and the novel-object protocols' step alike): a
  // wait that starts on a frame time has two, the last is kept.
  auto& frames = pending_.back().rgbd;
  if (b == "look" && frames.size() > 1) frames.erase(frames.begin(), frames.end() - 1);
}

void Session::set_context(const TrialRef& t, const std::string& behaviour) {
  if (!transcript_) return;
  transcript_->context = {objects_[t.object].spec.name, blocks_[t.block].name, behaviour,
                                  t.block * std::int64_t(protocol_.trials) + t.trial, attempt_};
}

RecordedInteraction Session::collect(const ProtocolStep& step, const TrialRef& t, std::int64_t start_ns) {
  const auto& lo = objects_[t.object];
  RecordedInteraction r;
  r.object = lo.spec.name;
  r.block = blocks_[t.block].name;
  r.behaviour = step.behaviour;
  // Numbered per object across its blocks, so every interaction of an object has its own trial.
  r.trial = t.block * std::int64_t(protocol_.trials) + t.trial;
  r.attempt = attempt_;
  r.seed = trial_seed_;
  r.grasp_assist_engaged = binding_->grasp_assist_engaged_this_trial();
  r.start_ns = start_ns;
  r.end_ns = robot_->now_ns();
  if (step.records(SensorKind::Rgbd) && robot_->rgbd()) r.rgbd = robot_->rgbd()->drain();
  if (step.records(SensorKind::Camera) && robot_->camera(0)) r.camera = robot_->camera(0)->drain();
  if (step.records(SensorKind::Proprio)) r.proprio = robot_->proprioception().drain();
  if (step.records(SensorKind::Audio) && robot_->microphone()) {
    auto blocks = robot_->microphone()->drain();
    if (!blocks.empty()) {
      r.audio = std::move(blocks.front());
      for (std::size_t i = 1; i < blocks.size(); ++i)
        r.audio.samples.insert(r.audio.samples.end(), blocks[i].samples.begin(), blocks[i].samples.end());
    }
  }
  // The experimenter knows how far its colour jitter moves each object's colour between trials.
  const double jitter = experimenter_config_.randomisation.colour_jitter;
  r.colours["block"] = tracked_colour(protocol_, "block", blocks_[t.block].rgb, jitter);
  r.colours["object"] = tracked_colour(protocol_, lo.spec.base_name, lo.spec.rgb, jitter);
  if (protocol_.colours.count("hand")) r.colours["hand"] = protocol_.colours.at("hand");
  r.truth.label = lo.label == sim::Label::Container ? "container" : "non-container";
  if (const auto truth = binding_->truth()) {
    r.truth.block_inside = truth->block_inside;
    r.truth.block_off_table = truth->block_off_table;
    r.truth.object_pose = truth->object_pose;
    r.truth.block_position = truth->block_position;
  } else {
    r.truth.known = false;
  }
  return r;
}

}  // namespace grounded::hal
