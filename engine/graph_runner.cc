#include "engine/graph_runner.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>

#include "engine/cpu_time.h"
#include "engine/record_log.h"
#include "engine/replay_check.h"
#include "engine/replay_source.h"
#include "engine/version.h"

namespace grounded {
namespace fs = std::filesystem;
using nlohmann::json;

ValidatedGraph load_and_validate(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics) {
  GraphSpec spec = load_graph_file(path, options, diagnostics);
  if (!diagnostics.ok() && spec.nodes.empty()) return {};
  return validate_graph(std::move(spec), diagnostics);
}

namespace {

std::string utc_now(const char* format) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

json stream_list(const ValidatedGraph& g, const std::vector<int>& streams) {
  json out = json::array();
  for (int s : streams) out.push_back({{"name", g.streams[s].name}, {"type", g.streams[s].type->name}});
  return out;
}

// Which streams to record: the named ones (each must exist and be
// serialisable) or every serialisable one.
Expected<std::vector<int>> choose_recorded(const ValidatedGraph& g, const std::vector<std::string>& names) {
  std::vector<int> out;
  if (names.empty()) {
    for (size_t s = 0; s < g.streams.size(); ++s)
      if (g.streams[s].type && g.streams[s].type->serializable()) out.push_back(int(s));
    return out;
  }
  for (const auto& name : names) {
    const int s = g.find_stream(name);
    if (s < 0) return Error("--record-streams: the graph has no stream '" + name + "'");
    if (!g.streams[s].type->serializable())
      return Error("--record-streams: stream '" + name + "' carries " + g.streams[s].type->name +
                   ", which has no byte form and cannot be recorded");
    out.push_back(s);
  }
  return out;
}

// Runs the replay check of a source node that has one; its outcome goes to `checks[node id]`.
Status check_replayed_source(const ValidatedGraph& g, int n, const std::string& log_path, const LogReader& reader,
                             const std::map<std::string, std::vector<Packet>>& recorded, bool allow_divergence,
                             json& checks) {
  const auto& node = g.nodes[size_t(n)];
  const ReplayChecker* checker = find_replay_checker(node.type->contract.type());
  if (!checker) return {};
  ReplayCheckInput in;
  in.graph = &g;
  in.node = n;
  in.log_path = log_path;
  in.log_header = &reader.header();
  in.log_truncated = reader.truncated();
  in.truncated_at = reader.truncated_at_offset();
  in.node_seed = node_seed(g.spec.seed, node.spec.id);
  in.graph_dir = g.spec.dir();
  const auto& outs = node.type->contract.outputs();
  for (size_t p = 0; p < outs.size(); ++p) {
    const int s = node.output_streams[p];
    if (s < 0) continue;
    if (const auto it = recorded.find(g.streams[s].name); it != recorded.end()) in.recorded[outs[p].name] = it->second;
  }
  auto result = (*checker)(in);
  if (!result) return Error(log_path + ": node '" + node.spec.id + "': " + result.error().message());
  json entry = result->report;
  entry["compared"] = result->compared;
  entry["matched"] = result->matched;
  entry["message"] = result->message;
  checks[node.spec.id] = entry;
  const std::string what = log_path + ": node '" + node.spec.id + "': " + result->message;
  if (result->compared && result->matched) {
    std::fprintf(stderr, "%s\n", what.c_str());
    return {};
  }
  if (!allow_divergence)
    return Error(what + (result->compared ? " (--allow-divergence replays the recorded streams anyway)"
                                          : " (--allow-divergence replays the recorded streams without the comparison)"));
  std::fprintf(stderr, "warning: %s (--allow-divergence: replaying the recorded streams)\n", what.c_str());
  return {};
}

// Reads a log and builds replay sources for every source node of the graph; runs the replay
// checks of the sources that have one.
Status prepare_replay(const std::string& log_path, const ValidatedGraph& g, RunOptions& options, bool allow_divergence,
                      json& checks) {
  auto reader = LogReader::open(log_path);
  if (!reader) return reader.error();
  const json& header = reader->header();
  const json streams = header.value("streams", json::array());
  std::map<std::string, std::vector<Packet>> recorded;  // stream name -> packets
  while (true) {
    auto rec = reader->next();
    if (!rec) return rec.error();
    if (!rec->has_value()) break;
    const LogRecord& r = **rec;
    if (r.stream >= streams.size()) return Error(log_path + ": record names stream index " + std::to_string(r.stream) + " not in the header");
    const std::string name = streams[r.stream].value("name", "");
    const PayloadType* type = PayloadTypeRegistry::instance().find(r.type);
    if (!type || !type->serializable()) return Error(log_path + ": stream '" + name + "' holds unknown payload type '" + r.type + "'");
    auto payload = type->deserialize(r.payload);
    if (!payload) return Error(log_path + ": stream '" + name + "': " + payload.error().message());
    recorded[name].push_back(Packet(*payload, type, r.timestamp_ns,
                                    r.meta.empty() ? nullptr : std::make_shared<const Metadata>(r.meta)));
  }
  if (reader->truncated())
    std::fprintf(stderr, "warning: %s was cut at byte %llu (the recording process died); replaying the %llu whole records before it\n",
                 log_path.c_str(), (unsigned long long)reader->truncated_at_offset(),
                 (unsigned long long)reader->records_read());
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    const auto& node = g.nodes[n];
    if (!node.type->contract.is_source()) continue;
    // Merge the source's recorded outputs back into one sequence ordered by
    // time (then port), which is the order the live source produced them in.
    std::vector<std::pair<std::string, Packet>> packets;
    const auto& outs = node.type->contract.outputs();
    for (size_t p = 0; p < outs.size(); ++p) {
      const int s = node.output_streams[p];
      if (s < 0) continue;
      const auto it = recorded.find(g.streams[s].name);
      const bool checked = find_replay_checker(node.type->contract.type()) != nullptr;
      if (it == recorded.end() && checked && allow_divergence) {
        // A log from before the node's checked output existed: its check will say so.
        std::fprintf(stderr, "warning: %s holds no stream '%s' of node '%s' (--allow-divergence: replayed empty)\n",
                     log_path.c_str(), g.streams[s].name.c_str(), node.spec.id.c_str());
        continue;
      }
      if (it == recorded.end())
        return Error("cannot replay source node '" + node.spec.id + "': stream '" + g.streams[s].name +
                     "' is not in " + log_path + " (record it with --record-streams" +
                     (checked ? "; --allow-divergence replays the log without it" : "") + ")");
      for (const auto& pk : it->second) {
        if (pk.type().name != g.streams[s].type->name)
          return Error(log_path + ": stream '" + g.streams[s].name + "' holds " + pk.type().name + ", the graph expects " +
                       g.streams[s].type->name);
        packets.emplace_back(outs[p].name, pk);
      }
    }
    std::stable_sort(packets.begin(), packets.end(),
                     [](const auto& a, const auto& b) { return a.second.timestamp() < b.second.timestamp(); });
    options.node_overrides[node.spec.id] = [packets] { return std::make_unique<detail::ReplaySourceNode>(packets); };
    GROUNDED_RETURN_IF_ERROR(check_replayed_source(g, int(n), log_path, *reader, recorded, allow_divergence, checks));
  }
  return {};
}

Status write_results(const fs::path& dir, const json& results) {
  const fs::path path = dir / "results.json";
  std::ofstream out(path, std::ios::binary);
  out << results.dump(2) << "\n";
  out.close();
  if (!out) return Error("cannot write " + path.string() + ": " + std::strerror(errno));
  return {};
}

}  // namespace

RunOutcome run_graph_file(const RunRequest& request) {
  RunOutcome outcome;
  const auto started = std::chrono::steady_clock::now();
  const ProcessCpu cpu_at_start = process_cpu();  // the run's CPU, not the program's start-up
  const std::string started_text = utc_now("%Y-%m-%dT%H:%M:%SZ");

  LoadOptions load = request.load;
  json replay_header;
  if (request.replay_path) {
    // A replay runs with the recorded params and seed, so it reproduces the
    // recorded run; explicit --set/--seed still win.
    auto reader = LogReader::open(*request.replay_path);
    if (!reader) {
      outcome.diagnostics.add(reader.error().message(), {*request.replay_path, 0, 0});
      return outcome;
    }
    replay_header = reader->header();
    std::vector<std::pair<std::string, std::string>> overrides;
    const json recorded_params = replay_header.value("params", json::object());
    auto set_explicitly = [&](const std::string& name) {
      return std::any_of(load.overrides.begin(), load.overrides.end(), [&](const auto& o) { return o.first == name; });
    };
    for (const auto& [k, v] : recorded_params.items()) {
      // The param `seed` comes back as the recorded seed (below), which sets it too.
      if (k != "seed" && !set_explicitly(k)) overrides.emplace_back(k, v.dump());
    }
    overrides.insert(overrides.end(), load.overrides.begin(), load.overrides.end());
    load.overrides = std::move(overrides);
    if (!load.seed && !set_explicitly("seed") && replay_header.contains("seed"))
      load.seed = replay_header["seed"].get<uint64_t>();
  }

  ValidatedGraph graph = load_and_validate(request.graph_path, load, outcome.diagnostics);
  if (!outcome.diagnostics.ok()) return outcome;

  outcome.output_dir = request.output_dir.empty()
                           ? fs::path("runs") / (graph.spec.name + "-" + utc_now("%Y%m%d-%H%M%S"))
                           : request.output_dir;
  std::error_code ec;
  fs::create_directories(outcome.output_dir, ec);
  if (ec) {
    outcome.diagnostics.add("cannot create output folder " + outcome.output_dir.string() + ": " + ec.message());
    return outcome;
  }

  RunOptions options;
  options.threads = request.threads;
  options.output_dir = outcome.output_dir;
  options.progress = request.progress;
  options.node_cpu = request.node_cpu;
  options.interrupt = request.interrupt;

  std::optional<LogWriter> writer;
  std::vector<int> log_index(graph.streams.size(), -1);
  json replay_checks = json::object();
  if (request.replay_path)
    outcome.status = prepare_replay(*request.replay_path, graph, options, request.allow_divergence, replay_checks);
  if (outcome.status && request.record_path) {
    auto chosen = choose_recorded(graph, request.record_streams);
    if (!chosen) {
      outcome.status = chosen.error();
    } else {
      for (size_t i = 0; i < chosen->size(); ++i) log_index[(*chosen)[i]] = int(i);
      json header{{"graph", graph.spec.name},   {"graph_file", graph.spec.file},
                  {"graph_text", graph.spec.text}, {"expanded", graph.spec.expanded()},
                  {"params", graph.spec.params}, {"seed", graph.spec.seed},
                  {"streams", stream_list(graph, *chosen)}, {"versions", version_info()},
                  {"started", started_text}};
      auto w = LogWriter::create(*request.record_path, header);
      if (!w) outcome.status = w.error();
      else writer.emplace(std::move(*w));
    }
  }
  if (writer) {
    options.observer = [&](int stream, const Packet& p) -> Status {
      if (log_index[stream] < 0) return {};
      return writer->append(uint32_t(log_index[stream]), p.timestamp(), p.meta(), p.type().name,
                            p.type().serialize(p.raw()));
    };
  }

  RunReport report;
  if (outcome.status) outcome.status = run_graph(graph, options, report);
  if (writer) {
    Status closed = writer->close();
    if (outcome.status && !closed) outcome.status = closed;
  }

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  json timing = json::object();
  for (size_t i = 0; i < report.node_stats.size(); ++i) {
    json& t = timing[graph.nodes[i].spec.id];
    t = {{"calls", report.node_stats[i].calls}, {"seconds", report.node_stats[i].seconds}};
    if (request.node_cpu) t["cpu_seconds"] = report.node_stats[i].cpu_seconds;
  }
  const ProcessCpu cpu_at_end = process_cpu();
  const ProcessCpu cpu{cpu_at_end.self_s - cpu_at_start.self_s, cpu_at_end.children_s - cpu_at_start.children_s};
  json provenance{{"graph_file", graph.spec.file},
                  {"graph_text", graph.spec.text},
                  {"params", graph.spec.params},
                  {"seed", graph.spec.seed},
                  {"hal", graph.spec.hal},
                  {"git", version_info()["git"]},
                  {"versions", version_info()},
                  {"host", host_name()},
                  {"started", started_text},
                  {"wall_s", wall_s},
                  {"sim_s", report.simulated_s},
                  {"threads", request.threads},
                  {"command_line", request.command_line},
                  {"node_time", timing},
                  {"cpu_s", {{"graph_process", cpu.self_s}, {"workers", cpu.children_s}}}};
  if (request.replay_path) {
    provenance["replayed_from"] = *request.replay_path;
    provenance["replay_commands"] = replay_checks;
  }
  if (request.record_path) provenance["recorded_to"] = *request.record_path;
  outcome.results_json = {{"graph", graph.spec.name}, {"results", report.results}, {"provenance", provenance}};
  // The node named `summary` (an evaluation node that gathers a graph's headline figures) is
  // lifted to the top level, where users and checks look for it.
  if (auto it = report.results.find("summary"); it != report.results.end()) {
    outcome.results_json["summary"] = *it;
    outcome.results_json["results"].erase("summary");
  }
  if (!outcome.status) outcome.results_json["error"] = outcome.status.error().message();
  if (report.interrupted) outcome.results_json["interrupted"] = true;
  // A run whose results cannot be saved has failed, whatever it computed.
  Status saved = write_results(outcome.output_dir, outcome.results_json);
  if (outcome.status && !saved) outcome.status = saved;
  return outcome;
}

json strip_provenance(const json& results) {
  json out = results;
  out.erase("provenance");
  return out;
}

std::string graph_to_dot(const ValidatedGraph& g) {
  auto escape = [](const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out;
  };
  auto quote = [&](const std::string& s) { return "\"" + escape(s) + "\""; };
  std::string out = "digraph " + quote(g.spec.name) + " {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
  for (const auto& n : g.nodes)  // DOT's \n is a line break inside a label
    out += "  " + quote(n.spec.id) + " [label=\"" + escape(n.spec.id) + "\\n" + escape(n.spec.type) + "\"];\n";
  for (const auto& s : g.streams) {
    if (s.producer.node < 0) continue;
    for (const auto& c : s.consumers)
      out += "  " + quote(g.nodes[s.producer.node].spec.id) + " -> " + quote(g.nodes[c.node].spec.id) +
             " [label=" + quote(s.name + " : " + (s.type ? s.type->name : "?")) + "];\n";
  }
  return out + "}\n";
}

}  // namespace grounded
