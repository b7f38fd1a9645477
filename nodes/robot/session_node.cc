// hal.Session: runs a trial protocol on the robot and emits what its sensors recorded, one
// behaviour (interaction) at a time, every packet tagged with the interaction's metadata.
// The binding is the graph's `hal: {binding: ...}` (default sim), which `grounded run --hal`
// overrides: sim, wam:emulated, wam:IF (hal/session/session_binding.h). Its `commands` output
// carries the session's robot transcript (every motion command and what the robot answered), so
// that `--record` keeps it. On replay (`grounded replay LOG` / `--hal replay:LOG`) the log stands
// in for this node's streams, and session_replay_node.cc runs the protocol and behaviours again
// on the `replay` robot binding to compare the commands with the recorded ones.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/progress_display.h"
#include "engine/registry.h"
#include "hal/session/session.h"
#include "hal/session/trial_rate.h"
#include "nodes/data/image.h"
#include "nodes/robot/robot_commands.h"
#include "nodes/robot/session_setup.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/data/table.h"

namespace grounded::robot {
namespace {

data::Table colour_table(const std::map<std::string, hal::ColourRange>& colours) {
  data::Table t;
  t.columns = {"h_min", "h_max", "s_min", "s_max", "v_min", "v_max"};
  t.values.resize(Eigen::Index(colours.size()), 6);
  Eigen::Index r = 0;
  for (const auto& [name, c] : colours) {
    t.rows.push_back(name);
    t.values.row(r++) << c.h_min, c.h_max, c.s_min, c.s_max, c.v_min, c.v_max;
  }
  return t;
}

data::Table proprio_table(const std::vector<hal::ProprioSample>& samples) {
  data::Table t;
  if (samples.empty()) return t;
  const Eigen::Index nq = samples[0].q.size(), nh = samples[0].hand.size();
  for (Eigen::Index j = 0; j < nq; ++j) t.columns.push_back("q" + std::to_string(j + 1));
  for (Eigen::Index j = 0; j < nq; ++j) t.columns.push_back("tau" + std::to_string(j + 1));
  for (Eigen::Index j = 0; j < nh; ++j) t.columns.push_back("hand" + std::to_string(j + 1));
  t.values.resize(Eigen::Index(samples.size()), 2 * nq + nh);
  for (size_t i = 0; i < samples.size(); ++i)
    t.values.row(Eigen::Index(i)) << samples[i].q.transpose(), samples[i].tau.transpose(), samples[i].hand.transpose();
  return t;
}

// The graph's binding: hal.binding, "sim" when the graph names none.
std::string binding_of(const Context& ctx) {
  const nlohmann::json& hal = ctx.hal();
  if (!hal.is_object() || !hal.contains("binding")) return "sim";
  if (!hal["binding"].is_string())
    throw std::invalid_argument("hal.binding: expected a string, one of " + hal::valid_session_bindings());
  return hal["binding"].get<std::string>();
}

// A real robot's trials are set up by its operator, asked on the terminal (nothing when stdin is
// not one: the binding then refuses to set a trial up, saying so). The run's status line steps
// aside while the question waits for its answer.
hal::OperatorPrompt terminal_prompt(ProgressDisplay* display) {
  if (!isatty(STDIN_FILENO)) return {};
  return [display](const std::string& instruction) {
    const std::string question = "[operator] " + instruction + " (Enter: done, q: stop the session) ";
    if (display) display->begin_question(question);
    else std::fputs(question.c_str(), stderr);
    std::string answer;
    const bool answered = static_cast<bool>(std::getline(std::cin, answer));
    if (display) display->end_question();
    if (!answered || answer == "q") throw std::runtime_error("the operator stopped the session");
  };
}

// The driver's lines as the node's notes, and its warnings as warnings (which --quiet does not
// silence), so that a terminal's status line is not broken by them. The display outlives the
// graph (`grounded run` finishes it after the run), and so the robot, which says its last line as
// it closes; without one (a library caller) they go to stderr.
hal::RobotLog robot_log(const Context& ctx) {
  ProgressDisplay* display = ctx.progress_display();
  if (!display) return {};
  return [display, source = ctx.node_id()](hal::RobotLogLevel level, const std::string& line) {
    if (level == hal::RobotLogLevel::Warning) display->warn(source, line);
    else display->note(source, line);
  };
}

}  // namespace

class SessionNode : public Node {
 public:
  static Contract contract() {
    return Contract("hal.Session",
                    "Runs a trial protocol on the robot of the graph's hal binding (sim, wam:emulated, wam:IF; "
                    "--hal overrides) and emits every recorded sensor stream, per interaction, with metadata "
                    "object/trial/behaviour/block/modality")
        .output("rgb", "Image", "ZCam colour frames 640x480 (20 fps) of recorded behaviours, at their sensor time")
        .output("depth", "DepthImage", "ZCam depth frames 320x240, same timestamps as rgb")
        .output("camera", "Image", "left head camera frames 640x480 (15 fps) of behaviours recording 'camera'")
        .output("audio", "Audio", "microphone, 44.1 kHz mono, one packet per interaction recording 'audio'")
        .output("proprio", "Matrix", "per interaction recording 'proprio': 500 Hz rows q1..q7, tau1..tau7, hand joints")
        .output("colours", "Matrix", "per interaction, at its start: HSV ranges (rows block, object[, hand]) of the "
                                     "tracked features, the experimenter's knowledge (for vision.ColorBlobTracker)")
        .output("interaction", "Matrix", "end-of-interaction marker at its end: one row start_s, end_s, trial, "
                                         "attempt, rgbd_frames, camera_frames, audio_samples, grasp_assist")
        .output("background", "Image", "one colour frame of the empty table, before anything is placed")
        .output("truth", "TruthLabels", "at the end: each object's class from the object set (evaluation only)")
        .output("interaction_truth", "TruthLabels",
                "at the end: per interaction <object>/<trial>/<behaviour>, block_inside, block_outside or "
                "block_off_table at its end, from the simulation's ground truth (evaluation only; unknown on "
                "a real robot)")
        .output("report", "Matrix", "at the end: one row trials, skipped_trials, failed_attempts, objects, simulated_s, "
                                   "assisted_trials (trials done in which the sim's grasp assist engaged)")
        .output("commands", "RobotCommands",
                "the session's robot transcript: every motion command the behaviours and the experimenter gave "
                "(waits, joint and Cartesian targets, hand open/grasp, trial resets) and what the robot answered, "
                "with trial, behaviour and session time; wire it so that --record keeps it for replay's comparison")
        .param_string("protocol", std::nullopt,
                      "a shipped protocol (ch4, ch5, ch5_novel, ...: graphs/protocols/<name>.yaml) or a protocol file")
        .param_list("objects", ParamKind::StringList, nlohmann::json::array(),
                    "a subset of the protocol's objects, in this order (e.g. a quick run); empty: the protocol's")
        .param_list("blocks", ParamKind::StringList, nlohmann::json::array(),
                    "blocks to use instead of the protocol's (names in graphs/objects/blocks.yaml); empty: the protocol's")
        .param_enum("grasp_assist", {"protocol", "on", "off"}, "protocol",
                    "the sim's grasp assist (a palm-object joint once a closing grasp is stable, logged per trial): "
                    "the protocol's setting, or on or off whatever it says")
        .param_int("trials", -1, "interactions per object and block; -1: the protocol's", -1, 1e7)
        .param_int("seed", -1, "session seed; -1 derives it from the graph seed", -1, 9.0e18)
        .param_bool("noise", true, "sensor noise (depth, pixels, room noise)")
        .param_list("behaviour_params", ParamKind::StringList, nlohmann::json::array(),
                    "behaviour options that differ from the defaults, as behaviour.field=value (e.g. "
                    "shake.duration_s=3, drop_block.settle_s=1); docs/hal.md lists the fields")
        .param_bool("progress", true, "print trials done, rate and time left on stderr")
        .param_int("workers", -1,
                   "worker processes simulating trials on the sim binding (each trial has a world of its own, so "
                   "the streams are the same for any count); -1: the run's --threads", -1, 256)
        .check_params(check_session_params);
  }

  Status open(Context& ctx) override {
    return data::guarded(ctx, "", [&]() -> Status {
      SessionSetup setup = session_setup(ctx.params(), [&](const std::string& f) { return ctx.input_path(f); }, ctx.seed());
      hal::Protocol& p = setup.protocol;
      hal::SessionOptions& o = setup.options;
      o.binding = binding_of(ctx);
      if (o.binding.rfind("wam:", 0) == 0 && o.binding != "wam:emulated") {
        o.operator_prompt = terminal_prompt(ctx.progress_display());
        o.robot_log = robot_log(ctx);
      }
      if (ctx.output_wired("commands")) o.transcript = &transcript_;
      const auto workers = ctx.param_json("workers").get<std::int64_t>();
      o.workers = workers < 0 ? ctx.threads() : int(workers);
      session_ = std::make_unique<hal::Session>(std::move(p), o);
      rate_ = hal::TrialRate(session_->workers());  // 0 (trials in this process): one at a time
      started_ = std::chrono::steady_clock::now();
      return {};
    });
  }

  Status process(Context& ctx) override {
    if (!sent_background_) {
      sent_background_ = true;
      const auto& bg = session_->background();
      if (!bg.colour.empty()) ctx.emit_at("background", data::Image{bg.colour}, bg.time_ns);
    }
    hal::RecordedInteraction r;
    bool more = false;
    try {
      more = session_->next(r);
    } catch (const std::exception& e) {
      return node_error(ctx, e.what());
    }
    ctx.add_simulated_seconds(session_->progress().sim_seconds - sim_reported_);
    sim_reported_ = session_->progress().sim_seconds;
    if (!more) return finish(ctx);
    emit_commands(ctx, r.start_ns);
    emit_interaction(ctx, r);
    show_progress(ctx, false);
    return {};
  }

 private:
  // What the robot was told since the last chunk, stamped at the interaction's start (nullopt:
  // the stream's next free time), which keeps the stream's timestamps increasing.
  void emit_commands(Context& ctx, std::optional<Timestamp> at) {
    if (transcript_.events.empty()) return;
    RobotCommands chunk{std::move(transcript_.events)};
    transcript_.events.clear();
    if (at) ctx.emit_at("commands", std::move(chunk), *at);
    else ctx.emit("commands", std::move(chunk));
  }

  void emit_interaction(Context& ctx, hal::RecordedInteraction& r) {
    Metadata base;
    base.object = r.object;
    base.trial = r.trial;
    base.behaviour = r.behaviour;
    base.block = r.block;
    auto with = [&](const char* modality) {
      Metadata m = base;
      m.modality = modality;
      return std::make_shared<const Metadata>(std::move(m));
    };
    const auto vision = with("vision");
    ctx.emit_at("colours", colour_table(r.colours), r.start_ns, vision);
    for (auto& f : r.rgbd) {
      ctx.emit_at("rgb", data::Image{f.colour}, f.time_ns, vision);
      ctx.emit_at("depth", data::DepthImage{f.depth}, f.time_ns, vision);
    }
    for (auto& f : r.camera) ctx.emit_at("camera", data::Image{f.image}, f.time_ns, vision);
    if (!r.audio.samples.empty()) {
      data::Audio a;
      a.sample_rate = r.audio.sample_rate;
      a.samples.reserve(r.audio.samples.size());
      for (std::int16_t s : r.audio.samples) a.samples.push_back(float(s) / 32768.0f);
      ctx.emit_at("audio", std::move(a), r.audio.time_ns, with("audio"));
    }
    if (!r.proprio.empty()) ctx.emit_at("proprio", proprio_table(r.proprio), r.proprio.front().time_ns, with("proprio"));
    data::Table marker;
    marker.columns = {"start_s", "end_s", "trial", "attempt", "rgbd_frames", "camera_frames", "audio_samples",
                      "grasp_assist"};
    marker.values.resize(1, 8);
    marker.values << double(r.start_ns) * 1e-9, double(r.end_ns) * 1e-9, double(r.trial), double(r.attempt),
        double(r.rgbd.size()), double(r.camera.size()), double(r.audio.samples.size()), r.grasp_assist_engaged ? 1 : 0;
    // One past every sample of the interaction, so the marker follows its last frame.
    ctx.emit_at("interaction", std::move(marker), r.end_ns + 1, base.object.empty() ? nullptr : with(""));
    // Ground truth of the interaction, kept apart for evaluation (a TruthLabels stream at the end).
    truth_items_.push_back(data::item_name(base, 0) + "/" + r.behaviour);
    truth_classes_.push_back(!r.truth.known           ? "unknown"
                             : r.truth.block_off_table ? "block_off_table"
                             : r.truth.block_inside    ? "block_inside"
                                                       : "block_outside");
  }

  // Everything the session reports travels on streams (not in this node's result), so that a
  // replay of a recorded session, which replaces this node by the log, reproduces it.
  Status finish(Context& ctx) {
    data::TruthLabels truth;
    for (const auto& o : session_->objects()) {
      truth.items.push_back(o.spec.name);
      truth.classes.push_back(o.label == sim::Label::Container ? "container" : "non-container");
    }
    ctx.emit("truth", std::move(truth));
    ctx.emit("interaction_truth", data::TruthLabels{std::move(truth_items_), std::move(truth_classes_)});
    const auto& p = session_->progress();
    data::Table report;
    report.columns = {"trials", "skipped_trials", "failed_attempts", "objects", "simulated_s", "assisted_trials"};
    report.values.resize(1, 6);
    report.values << double(p.trials_done), double(p.skipped.size()), double(p.failed_attempts),
        double(session_->objects().size()), p.sim_seconds, double(p.assisted_trials);
    ctx.emit("report", std::move(report));
    emit_commands(ctx, std::nullopt);
    for (const auto& s : p.skipped) ctx.note("skipped after repeated failed grasps: " + s);
    show_progress(ctx, true);
    ctx.stop();
    // Nothing was recorded: say why here rather than leave the first node that needed data to
    // fail on having none.
    if (p.trials_done == 0 && !p.skipped.empty()) {
      // A simulated world (sim, wam:emulated) has the assist; a real robot simulates nothing.
      const bool assist_off = !session_->protocol().grasp_assist && p.sim_seconds > 0;
      return node_error(ctx, "every one of the " + std::to_string(p.skipped.size()) +
                                 " trials was skipped after repeated failed grasps, so nothing was recorded" +
                                 (assist_off ? " (the sim's grasp assist is off, and by friction alone the hand "
                                               "lifts no object by its rim: sim/README.md)"
                                             : ""));
    }
    return {};
  }

  // Display only: wall-clock rate and time left (never stored in results).
  void show_progress(Context& ctx, bool final) {
    if (!ctx.param<bool>("progress")) return;
    const auto& p = session_->progress();
    if (!final && p.trials_done == last_shown_) return;
    last_shown_ = p.trials_done;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    rate_.finished(p.trials_done, wall);
    char line[200];
    const std::string repeated = p.failed_attempts ? ", " + std::to_string(p.failed_attempts) + " failed grasp" +
                                                         (p.failed_attempts == 1 ? "" : "s") + " repeated"
                                                   : "";
    if (final) {  // stays on screen (and in a log) as a line of its own
      std::snprintf(line, sizeof line, "%lld trial%s in %.0f s (%.2f trials/s), %.0f s simulated%s",
                    (long long)p.trials_done, p.trials_done == 1 ? "" : "s", wall,
                    wall > 0 ? double(p.trials_done) / wall : 0.0, p.sim_seconds, repeated.c_str());
      ctx.status("");
      ctx.note(line);
      return;
    }
    // A run too short to learn its rate (fewer trials than two rounds) shows no time left at all.
    const std::optional<double> left = rate_.seconds_left(p.trials_total);
    const std::string left_text = left ? ", " + std::to_string(std::llround(*left)) + " s left"
                                  : rate_.known_from() < p.trials_total
                                      ? ", time left from trial " + std::to_string(rate_.known_from())
                                      : "";
    std::snprintf(line, sizeof line, "trial %lld/%lld, %.2f trials/s%s, %.0f s simulated%s", (long long)p.trials_done,
                  (long long)p.trials_total, rate_.per_second(), left_text.c_str(), p.sim_seconds, repeated.c_str());
    ctx.status(line);
  }

  hal::RobotTranscript transcript_;  // declared before session_, which records into it
  std::unique_ptr<hal::Session> session_;
  std::chrono::steady_clock::time_point started_;
  hal::TrialRate rate_{1};
  bool sent_background_ = false;
  double sim_reported_ = 0;
  std::int64_t last_shown_ = -1;
  std::vector<std::string> truth_items_, truth_classes_;
};
GROUNDED_REGISTER_NODE(SessionNode);

}  // namespace grounded::robot
