#include "hal/session/session.h"

#include <stdexcept>

#include "hal/behaviours/block_behaviours.h"
#include "hal/behaviours/object_behaviours.h"
#include "hal/behaviours/push_wave.h"
#include "sim/render/counter_rng.h"
#include "sim/render/demo_scene.h"  // look_at
#include "sim/world/experimenter.h"

namespace grounded::hal {
namespace {

// Mixes one part of a trial's identity into its seed (SplitMix64's output function).
std::uint64_t mix(std::uint64_t h, std::uint64_t v) { return sim::mix64(h + 0x9E3779B97F4A7C15ull * v); }

// The width of the object's upper edge (where the hand grasps it and what the ch5 drop-point
// spread is proportional to): the rim upright, the former base flipped over.
double upper_width(const sim::ObjectSpec& s) { return s.pose == sim::Pose::Upright ? s.top.x() : s.bottom.x(); }

DropPointDistribution drop_points(const DropPointSpec& d, const sim::ObjectSpec& s) {
  switch (d.kind) {
    case DropPointSpec::Kind::Ch4: return DropPointDistribution::ch4();
    case DropPointSpec::Kind::Ch5: return DropPointDistribution::ch5(upper_width(s), d.sd_per_width);
    case DropPointSpec::Kind::Ch6: return DropPointDistribution::ch6();
  }
  return DropPointDistribution::ch5(upper_width(s), d.sd_per_width);
}


std::vector<sim::LabelledObject> select_objects(const Protocol& p) {
  auto all = names_a_file(p.object_set) ? sim::load_object_set(p.object_set) : sim::load_shipped_object_set(p.object_set);
  if (p.objects.empty()) return all;
  std::vector<sim::LabelledObject> out;
  for (const auto& name : p.objects) {
    try {
      out.push_back(sim::find_object(all, name));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(protocol_where(p, p.select_line, p.select_line > 0 ? "select" : "objects (a session's subset)") +
                                  e.what() + " '" + p.object_set + "'");
    }
  }
  return out;
}

}  // namespace

Session::Session(Protocol protocol, SessionOptions options) : Session(std::move(protocol), std::move(options), nullptr) {}

Session::Session(Protocol protocol, SessionOptions options, std::unique_ptr<SessionBinding> binding)
    : protocol_(std::move(protocol)), options_(std::move(options)) {
  if (options_.trials >= 0) protocol_.trials = options_.trials;
  check_grasp_steps(protocol_);
  objects_ = select_objects(protocol_);
  const auto shipped_blocks = sim::load_shipped_blocks();
  for (const auto& b : protocol_.blocks) {
    try {
      blocks_.push_back(sim::find_block(shipped_blocks, b));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(protocol_where(protocol_, protocol_.blocks_line, protocol_.blocks_line > 0 ? "blocks" : "blocks (a session's subset)") + e.what());
    }
  }
  const int n_obj = static_cast<int>(objects_.size()), n_blk = static_cast<int>(blocks_.size());
  if (protocol_.order == TrialOrder::RoundRobin) {
    for (std::int64_t t = 0; t < protocol_.trials; ++t)
      for (int o = 0; o < n_obj; ++o)
        for (int b = 0; b < n_blk; ++b) schedule_.push_back({o, b, t});
  } else {
    for (int o = 0; o < n_obj; ++o)
      for (int b = 0; b < n_blk; ++b)
        for (std::int64_t t = 0; t < protocol_.trials; ++t) schedule_.push_back({o, b, t});
  }
  looked_.assign(objects_.size(), false);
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
    s.operator_prompt = options_.operator_prompt;
    s.wam_bus_monitor = options_.wam_bus_monitor;
    binding = make_session_binding(options_.binding, s);
  }
  if (options_.transcript) {
    options_.transcript->context = {"", "", "start", -1, 0};
    binding = make_recording_binding(std::move(binding), options_.transcript);
  }
  binding_ = std::move(binding);
  robot_ = &binding_->robot();
  check_sensors();
  // The empty table, before the experimenter puts anything on it.
  robot_->wait(0.06);
  if (auto* cam = robot_->rgbd()) {
    auto frames = cam->drain();
    if (!frames.empty()) background_ = std::move(frames.back());
  }
  discard_buffers();
}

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
    const TrialRef t = schedule_[next_trial_];
    if (run_trial(t)) {
      looked_[t.object] = true;
      for (auto& r : pending_) ready_.push_back(std::move(r));
      pending_.clear();
      ++next_trial_;
      ++progress_.trials_done;
      attempt_ = 0;
    } else {
      pending_.clear();
      ++progress_.failed_attempts;
      if (++attempt_ > protocol_.grasp_retries) {
        // Given up: the trial is left out (nothing of it is emitted) and the session goes on, so
        // one object the hand cannot hold does not cost the whole run; it is counted and named.
        progress_.skipped.push_back(objects_[t.object].spec.name + "/" + std::to_string(t.trial) + " (" +
                                    blocks_[t.block].name + ")");
        ++next_trial_;
        attempt_ = 0;
      }
    }
    progress_.sim_seconds = binding_->simulated_seconds();
  }
  out = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

bool Session::run_trial(const TrialRef& t) {
  const auto& object = objects_[t.object].spec;
  trial_seed_ = mix(mix(mix(mix(options_.seed, t.object), t.block), t.trial), attempt_);
  set_context(t, "reset");
  binding_->reset_trial(object, blocks_[t.block], trial_seed_);
  binding_->set_cameras_active(false);
  discard_buffers();
  if (protocol_.look_first && !looked_[t.object]) {
    // A still frame of the object on the table, the arm at its ready pose, for visual models.
    const ProtocolStep look{"look", {SensorKind::Rgbd}};
    bool ok = true;
    // Marked done in next() only when the trial completes: a failed attempt discards what it
    // recorded, its look included, so the next attempt looks again.
    run_step(look, t, trial_seed_, ok, false);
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
  const BehaviourParams& bp = options_.behaviours;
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
  if (!step.record.empty()) pending_.push_back(collect(step, t, start));
}

void Session::set_context(const TrialRef& t, const std::string& behaviour) {
  if (!options_.transcript) return;
  options_.transcript->context = {objects_[t.object].spec.name, blocks_[t.block].name, behaviour,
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
  auto colour_of = [&](const std::string& key, const Eigen::Vector3f& rgb) {
    const auto it = protocol_.colours.find(key);
    return it != protocol_.colours.end() ? it->second : colour_range_for(rgb[0], rgb[1], rgb[2]);
  };
  r.colours["block"] = colour_of("block", blocks_[t.block].rgb);
  r.colours["object"] = colour_of(lo.spec.base_name, lo.spec.rgb);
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
