// hal.Session's replay check (engine/replay_check.h): on `grounded replay LOG --graph G` the
// session's protocol and behaviours run again, with G's params, against the `replay` robot
// binding (hal/session/robot_transcript.h): it answers every query with the recorded answer,
// serves the recorded sensor streams at their original timestamps and compares every motion
// command with the recorded one, and each interaction the replayed session collects from those
// streams with what the recording's session emitted (its `interaction` marker: span, frame and
// sample counts; else its start). The graph itself then runs on the recorded streams.
#include <algorithm>
#include <cmath>
#include <map>

#include "engine/replay_check.h"
#include "nodes/data/image.h"
#include "nodes/data/signals.h"
#include "nodes/data/table.h"
#include "nodes/robot/robot_commands.h"
#include "nodes/robot/session_setup.h"

namespace grounded::robot {
namespace {

using nlohmann::json;

const std::vector<Packet>* recorded(const ReplayCheckInput& in, const char* output) {
  const auto it = in.recorded.find(output);
  return it == in.recorded.end() ? nullptr : &it->second;
}

// The session's sensor streams back as the samples its robot delivered.
hal::ReplaySensorStreams sensor_streams(const ReplayCheckInput& in) {
  hal::ReplaySensorStreams s;
  std::map<Timestamp, const Packet*> depth;
  if (const auto* d = recorded(in, "depth"))
    for (const auto& p : *d) depth[p.timestamp()] = &p;
  if (const auto* bg = recorded(in, "background"))
    for (const auto& p : *bg) s.rgbd.push_back({p.timestamp(), 0, p.get<data::Image>().bgr, cv::Mat()});
  if (const auto* rgb = recorded(in, "rgb"))
    for (const auto& p : *rgb) {
      const auto d = depth.find(p.timestamp());
      s.rgbd.push_back({p.timestamp(), 0, p.get<data::Image>().bgr,
                        d == depth.end() ? cv::Mat() : d->second->get<data::DepthImage>().metres});
    }
  std::stable_sort(s.rgbd.begin(), s.rgbd.end(), [](const auto& a, const auto& b) { return a.time_ns < b.time_ns; });
  if (const auto* cam = recorded(in, "camera"))
    for (const auto& p : *cam) s.camera.push_back({p.timestamp(), 0, p.get<data::Image>().bgr});
  if (const auto* audio = recorded(in, "audio"))
    for (const auto& p : *audio) {
      const auto& a = p.get<data::Audio>();
      hal::AudioBlock b{p.timestamp(), 0, int(a.sample_rate), {}};
      b.samples.reserve(a.samples.size());
      for (float v : a.samples) b.samples.push_back(std::int16_t(std::lround(double(v) * 32768.0)));
      s.audio.push_back(std::move(b));
    }
  if (const auto* proprio = recorded(in, "proprio"))
    for (const auto& p : *proprio) {
      const auto& t = p.get<data::Table>();
      Eigen::Index nq = 0, nh = 0;
      for (const auto& c : t.columns) {
        if (c.rfind("hand", 0) == 0) ++nh;
        else if (!c.empty() && c[0] == 'q') ++nq;
      }
      for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
        hal::ProprioSample ps;
        ps.time_ns = p.timestamp();
        ps.q = t.values.row(r).segment(0, nq).transpose();
        ps.dq = Eigen::VectorXd::Zero(nq);
        ps.tau = t.values.row(r).segment(nq, nq).transpose();
        ps.hand = t.values.row(r).segment(2 * nq, nh).transpose();
        s.proprio.push_back(std::move(ps));
      }
    }
  return s;
}

// The graph params whose values differ from the recording's, for the divergence message.
std::string changed_params(const ReplayCheckInput& in) {
  const json was = in.log_header->value("params", json::object());
  const json& now = in.graph->spec.params;
  std::string out;
  if (in.log_header->contains("seed") && (*in.log_header)["seed"] != json(in.graph->spec.seed))
    out = "the graph seed (recorded " + (*in.log_header)["seed"].dump() + ", now " + std::to_string(in.graph->spec.seed) + ")";
  for (const auto& [k, v] : now.items())
    if (!was.contains(k) || was[k] != v)
      out += (out.empty() ? "" : ", ") + k + " (recorded " + (was.contains(k) ? was[k].dump() : "none") + ", now " +
             v.dump() + ")";
  return out;
}

// What the session node emitted of interaction i, as its `interaction` marker (else its
// `colours`, one per interaction at its start) recorded it, against what the replayed session
// collected from the replay robot's sensors: "" when they agree.
std::string compare_interaction(const ReplayCheckInput& in, std::size_t i, const hal::RecordedInteraction& r) {
  const std::vector<Packet>* marks = recorded(in, "interaction");
  const std::vector<Packet>* colours = recorded(in, "colours");
  const std::vector<Packet>* list = marks ? marks : colours;
  if (!list) return "";
  const std::string what = "interaction " + std::to_string(i + 1) + " (" + r.object + "/" + std::to_string(r.trial) +
                           "/" + r.behaviour + ")";
  if (i >= list->size()) return what + " is not in the recording";
  const Packet& p = (*list)[i];
  const Metadata& m = p.meta();
  if (m.object != r.object || m.trial != r.trial || m.behaviour != r.behaviour)
    return what + ": the recording's is " + m.object + "/" + std::to_string(m.trial) + "/" + m.behaviour;
  if (!marks) return p.timestamp() == r.start_ns ? "" : what + " starts at another time than the recording's";
  const auto& v = p.get<data::Table>().values;
  const double now[] = {double(r.start_ns) * 1e-9, double(r.end_ns) * 1e-9, double(r.trial), double(r.attempt),
                        double(r.rgbd.size()), double(r.camera.size()), double(r.audio.samples.size())};
  static const char* names[] = {"start_s", "end_s", "trial", "attempt", "rgbd_frames", "camera_frames", "audio_samples"};
  for (Eigen::Index c = 0; c < 7 && c < v.cols(); ++c)
    if (v(0, c) != now[c])
      return what + ": " + names[c] + " recorded " + std::to_string(v(0, c)) + ", replayed " + std::to_string(now[c]);
  return "";
}

std::string compare_count(const ReplayCheckInput& in, std::size_t interactions) {
  const std::vector<Packet>* list = recorded(in, "interaction") ? recorded(in, "interaction") : recorded(in, "colours");
  if (!list || list->size() == interactions) return "";
  return "the replay collected " + std::to_string(interactions) + " interactions, the recording has " +
         std::to_string(list->size());
}

json event_json(const hal::RobotEvent& e) {
  return {{"command", hal::robot_event_name(e.kind)}, {"object", e.object}, {"block", e.block}, {"trial", e.trial},
          {"attempt", e.attempt}, {"behaviour", e.behaviour}, {"session_time_s", double(e.time_ns) * 1e-9}};
}

Expected<ReplayCheckResult> check_session(const ReplayCheckInput& in) {
  ReplayCheckResult out;
  const auto* chunks = recorded(in, "commands");
  if (!chunks || chunks->empty()) {
    out.message = "the log holds no motion commands of this session (recorded before they were logged, or with "
                  "hal.Session's `commands` output not wired to a stream): commands not compared";
    return out;
  }
  std::vector<hal::RobotEvent> events;
  for (const auto& p : *chunks) {
    const auto& c = p.get<RobotCommands>();
    events.insert(events.end(), c.events.begin(), c.events.end());
  }
  std::size_t recorded_commands = 0;
  for (const auto& e : events) recorded_commands += hal::is_command(e.kind) ? 1 : 0;

  const auto& node = in.graph->nodes[size_t(in.node)];
  hal::RobotTranscript now;
  try {
    SessionSetup setup = session_setup(
        node.params, [&](const std::string& f) { return input_path(in.graph_dir, f); }, in.node_seed);
    setup.options.transcript = &now;
    auto binding = hal::make_replay_binding(std::move(events), sensor_streams(in), &now);
    hal::SessionBinding* replay = binding.get();
    hal::Session session(std::move(setup.protocol), std::move(setup.options), std::move(binding));
    hal::RecordedInteraction r;
    std::size_t interactions = 0;
    std::string mismatch;
    while (session.next(r) && mismatch.empty()) mismatch = compare_interaction(in, interactions++, r);
    if (mismatch.empty()) hal::finish_replay(*replay);
    if (mismatch.empty()) mismatch = compare_count(in, interactions);
    if (!mismatch.empty()) {
      out.compared = true;
      out.message = "the replayed session's interactions differ from the recording's: " + mismatch;
      if (in.log_truncated)
        out.message += "; the log was cut at byte " + std::to_string(in.truncated_at) + " (the recording process died)";
      out.report = {{"recorded_commands", recorded_commands}, {"interaction", mismatch}};
      return out;
    }
    std::size_t commands = 0;
    for (const auto& e : now.events) commands += hal::is_command(e.kind) ? 1 : 0;
    out.compared = out.matched = true;
    out.message = "motion commands match the recording (" + std::to_string(commands) + " commands, " +
                  std::to_string(session.progress().trials_done) + " trial(s), " + std::to_string(interactions) +
                  " interaction(s))";
    out.report = {{"commands", commands}, {"trials", session.progress().trials_done}, {"interactions", interactions}};
    return out;
  } catch (const hal::ReplayDivergence& d) {
    const auto& x = d.details();
    out.compared = true;
    out.matched = false;
    out.message = std::string("motion commands diverge from the recording: ") + d.what();
    if (in.log_truncated && x.recorded_missing)
      out.message += "; the log was cut at byte " + std::to_string(in.truncated_at) +
                     " (the recording process died): the recording ends there";
    const std::string changed = changed_params(in);
    if (!changed.empty()) out.message += "; differs from the recording: " + changed;
    json div = {{"command", x.commands_before + 1}, {"field", x.field}, {"recorded", x.recorded_value},
                {"now", x.now_value},        {"tolerance", x.tolerance}};
    if (!x.recorded_missing) div["recorded_command"] = event_json(x.recorded);
    if (!x.now_missing) div["now_command"] = event_json(x.now);
    out.report = {{"recorded_commands", recorded_commands}, {"divergence", div}};
    return out;
  } catch (const std::exception& e) {
    return Error(std::string("replaying the session's commands: ") + e.what());
  }
}

}  // namespace
}  // namespace grounded::robot

GROUNDED_REGISTER_REPLAY_CHECK("hal.Session", grounded::robot::check_session);
