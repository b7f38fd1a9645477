#include "cli/commands.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <opencv2/core/utility.hpp>

#include "engine/graph_loader.h"
#include "engine/graph_runner.h"
#include "engine/progress_display.h"
#include "engine/record_log_scan.h"
#include "engine/registry.h"
#include "engine/results_diff.h"
#include "engine/run_profile.h"
#include "engine/suggest.h"
#include "engine/version.h"
#include "sim/render/frame_pool.h"

namespace grounded::cli {

std::string version_text() {
  const auto v = version_info();
  return "grounded " + v["grounded"].get<std::string>() + " (" + v["git"].get<std::string>() + ")";
}

namespace {

// "k=v" -> (k, v); the error names the argument.
bool parse_sets(const std::vector<std::string>& sets, LoadOptions& load) {
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "command line: error: --set " << s << ": expected name=value\n";
      return false;
    }
    load.overrides.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return true;
}

// --seed as a whole number in 0..2^64-1. Parsed by us (parse_seed) rather than by CLI11, whose
// conversion wraps "-1" to 2^64-1 and saturates numbers past the range instead of refusing them.
bool parse_seed_option(const std::optional<std::string>& text, LoadOptions& load) {
  if (!text) return true;
  load.seed = parse_seed(*text);
  if (!load.seed) std::cerr << "command line: error: --seed " << *text << ": expected " << kSeedRange << "\n";
  return load.seed.has_value();
}

// The options every graph command shares (--set, --seed) into `load`; false after printing why.
bool parse_load_options(const std::vector<std::string>& sets, const std::optional<std::string>& seed,
                        LoadOptions& load) {
  return parse_sets(sets, load) && parse_seed_option(seed, load);
}

void print(const Diagnostics& d) { std::cerr << d.to_string(); }

// A number of zero or more, refused in words (CLI11's NonNegativeNumber prints its range as
// "0.000000 to 1797693134862315708145...").
const CLI::Validator non_negative(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !(v >= 0) || !std::isfinite(v)) return "expected a number of 0 or more";
      return {};
    },
    "NUMBER >= 0");

// A finished run's results.json, given its folder or the file; nullopt after printing why.
std::optional<nlohmann::json> read_results(const std::string& run_path) {
  std::filesystem::path path = run_path;
  if (std::filesystem::is_directory(path)) path /= "results.json";
  std::ifstream in(path);
  if (!in) {
    std::cerr << path.string() << ": error: cannot read it (a run folder or its results.json)\n";
    return std::nullopt;
  }
  try {
    nlohmann::json results = nlohmann::json::parse(in);
    if (results.is_object() && results.contains("results")) return results;
    std::cerr << path.string() << ": error: not a run's results (no \"results\" object at the top)\n";
  } catch (const nlohmann::json::parse_error& e) {
    std::cerr << path.string() << ": error: not JSON: " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace

void Commands::add_to(CLI::App& app) {
  auto add_graph_options = [&](CLI::App* sub) {
    // One value per occurrence, so `--plugin lib.so GRAPH` leaves GRAPH alone.
    sub->add_option("--set", sets, "override a graph param: name=value (repeatable)")->allow_extra_args(false);
    sub->add_option("--plugin", plugins, "load node types from a shared library (repeatable)")->allow_extra_args(false);
    sub->add_option("--seed", seed,
                    "graph seed, a whole number from 0 to 2^64-1 (also sets the param 'seed' if the graph has one)");
  };

  auto* run_cmd = app.add_subcommand("run", "run a graph file");
  run_cmd->add_option("graph", graph, "graph file (YAML)")->required();
  add_graph_options(run_cmd);
  run_cmd->add_option("--out", out, "output folder (default runs/<graph>-<time>/)");
  run_cmd->add_option("--threads", threads, "worker threads (results are identical for any count)")
      ->check(CLI::Range(1, 256));
  run_cmd->add_option("--record", record, "record streams to this log file");
  run_cmd->add_option("--record-streams", record_streams, "streams to record (default: all that can be)")
      ->delimiter(',');
  run_cmd->add_flag("--quiet", quiet, "no progress on stderr");
  run_cmd->add_flag("--profile", profile,
                    "measure each node's CPU time too, and print where the time went at the end (stderr)");
  run_cmd->add_flag("--allow-divergence", allow_divergence,
                    "with --hal replay:LOG: motion commands that differ from the recording (or a log without "
                    "them) are a warning, not an error");
  run_cmd->add_option("--hal", hal,
                      "robot binding, overriding the graph's hal: section: sim (the simulation), wam:emulated (the "
                      "WAM driver over an emulated CAN bus, the simulation's arm and sensors), wam:IF (a real WAM "
                      "on SocketCAN interface IF, e.g. wam:can0) or replay:LOG (the robot's recorded streams, as "
                      "`grounded replay LOG`)");
  run_cmd->callback([this] {
    if (hal.rfind("replay:", 0) == 0 && hal.size() > 7) {
      log = hal.substr(7);
      run(true);
    } else if (hal.empty() || hal == "sim" || (hal.rfind("wam:", 0) == 0 && hal.size() > 4)) {
      run(false);
    } else {
      std::cerr << "grounded run: --hal " << hal
                << ": unknown binding (valid: sim, wam:emulated, wam:<CAN interface> e.g. wam:can0, wam:udp:127.0.0.1:PORT, replay:LOG)\n";
      exit_code = 2;
    }
  });

  auto* replay_cmd = app.add_subcommand("replay", "run a graph with its sources replaced by a recorded log");
  replay_cmd->add_option("log", log, "log written by run --record")->required();
  replay_cmd->add_option("--graph", graph, "graph file (YAML)")->required();
  add_graph_options(replay_cmd);
  replay_cmd->add_option("--out", out, "output folder (default runs/<graph>-<time>/)");
  replay_cmd->add_option("--threads", threads, "worker threads")->check(CLI::Range(1, 256));
  replay_cmd->add_flag("--quiet", quiet, "no progress on stderr");
  replay_cmd->add_flag("--profile", profile,
                    "measure each node's CPU time too, and print where the time went at the end (stderr)");
  replay_cmd->add_flag("--allow-divergence", allow_divergence,
                       "motion commands that differ from the recording (or a log without them) are a warning, not "
                       "an error: the graph runs on the recorded streams");
  replay_cmd->callback([this] { run(true); });

  auto* validate_cmd = app.add_subcommand("validate", "check a graph file and report every error");
  validate_cmd->add_option("graph", graph, "graph file (YAML)")->required();
  add_graph_options(validate_cmd);
  validate_cmd->callback([this] { validate(); });

  auto* nodes_cmd = app.add_subcommand("nodes", "list node types, or describe one");
  nodes_cmd->add_option("--describe", describe, "node type to describe");
  nodes_cmd->add_flag("--json", json, "machine-readable description");
  nodes_cmd->add_option("--plugin", plugins, "load node types from a shared library (repeatable)")
      ->allow_extra_args(false);
  nodes_cmd->callback([this] { nodes(); });

  auto* dot_cmd = app.add_subcommand("dot", "print the expanded graph as Graphviz DOT");
  dot_cmd->add_option("graph", graph, "graph file (YAML)")->required();
  add_graph_options(dot_cmd);
  dot_cmd->callback([this] { dot(); });

  auto* log_cmd = app.add_subcommand("log", "inspect a recorded log");
  auto* info_cmd = log_cmd->add_subcommand("info", "summarise a log: streams, records, cut or corrupt frames");
  info_cmd->add_option("log", log, "log file")->required();
  info_cmd->add_flag("--json", json, "machine-readable summary");
  info_cmd->callback([this] { log_info(); });
  log_cmd->require_subcommand(1);

  auto* profile_cmd =
      app.add_subcommand("profile", "where a finished run's time went: wall and CPU seconds per node");
  profile_cmd->add_option("run", run_path, "run folder (the --out of grounded run) or its results.json")->required();
  profile_cmd->add_option("--min-seconds", profile_min_seconds, "nodes under this wall time are counted in one line")
      ->check(non_negative);
  profile_cmd->callback([this] { show_profile(); });

  auto* diff_cmd = app.add_subcommand(
      "diff", "compare two finished runs' results, provenance aside: exit 0 if the same, 1 if not, 2 on error");
  diff_cmd->add_option("first", run_path, "run folder or its results.json")->required();
  diff_cmd->add_option("second", other_run_path, "run folder or its results.json")->required();
  diff_cmd->add_option("--rel", diff_relative,
                       "numbers count as the same within this fraction of the larger (default 0: exactly)")
      ->check(non_negative);
  diff_cmd->add_option("--abs", diff_absolute, "... or within this much (default 0)")->check(non_negative);
  diff_cmd->add_option("--only", diff_only,
                       "compare this part alone, e.g. summary or summary.combinations[\"flip/audio\"] (repeatable)")
      ->allow_extra_args(false);
  diff_cmd->add_option("--max", diff_max, "differences shown, at most (0: all)")->check(CLI::Range(0, 1 << 30));
  diff_cmd->callback([this] { diff(); });
}

bool Commands::load_plugins() {
  for (const auto& p : plugins) {
    const Status s = load_plugin(p);
    if (!s) {
      std::cerr << s.error().to_string() << "\n";
      exit_code = 2;
      return false;
    }
  }
  return true;
}

namespace {
// Ctrl-C: the first asks the run to stop cleanly (sources stop, the graph drains, results.json and
// the log are written); a second one, while that drains, ends the process at once.
std::atomic<bool> g_interrupt{false};
extern "C" void on_sigint(int) {
  if (g_interrupt.exchange(true)) std::_Exit(130);
}
}  // namespace

void Commands::run(bool replay) {
  if (!load_plugins()) return;
  RunRequest req;
  req.graph_path = graph;
  if (!parse_load_options(sets, seed, req.load)) {
    exit_code = 2;
    return;
  }
  req.threads = threads;
  req.output_dir = out;
  if (!record.empty()) req.record_path = record;
  req.record_streams = record_streams;
  if (replay) req.replay_path = log;
  else if (!hal.empty()) req.load.hal_binding = hal;  // the session nodes read it (Context::hal)
  req.allow_divergence = allow_divergence;
  // A terminal gets a status line; a log file (or CI) the notes and a status line a minute.
  ProgressDisplay::Options display_options;
  display_options.mode = ProgressDisplay::mode_for_stderr(quiet);
  ProgressDisplay display(std::move(display_options));
  req.progress = &display;
  req.command_line = command_line;
  req.node_cpu = profile;
  req.interrupt = &g_interrupt;
  // The engine's threads (and the sessions' worker processes) are the run's parallelism; OpenCV's
  // own pool only adds threads that spin waiting for work between the nodes' small calls (a
  // 4-object chapter-5 run: 32.3 s with it, 29.2 s without on one thread; 28.2 s and 23.3 s on
  // two, on the 2-core VM). Results do not depend on it.
  cv::setNumThreads(0);
  // Images of ~0.3-1.2 MB are made and freed for every frame by every vision node. glibc hands
  // freed memory at the top of the heap back to the kernel past a threshold that adapts to a
  // few MB, and the next frame faults it in again; with the simulation in worker processes the
  // graph's process does little else, and a 3-trial chapter-5 run on two threads took 198 s,
  // its tracking 4.7x slower than on one thread. Kept in the heap (up to 256 MB free at the top,
  // frames never mmapped on their own): 121 s, the same bytes.
  sim::keep_freed_memory_in_heap(std::size_t{256} << 20);
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  const RunOutcome outcome = run_graph_file(req);
  signal(SIGINT, SIG_DFL);
  display.finish();  // before anything else is printed: the status line goes
  if (!outcome.diagnostics.ok()) {
    print(outcome.diagnostics);
    exit_code = 2;
    return;
  }
  // Interrupted, a node may then fail for want of the data the stopped sources never sent (a
  // session's truth labels, say): the interrupt is what the user needs to read first.
  const bool interrupted = outcome.results_json.value("interrupted", false);
  if (interrupted)
    std::cerr << "interrupted: the sources were stopped early; results.json holds what was processed until then\n";
  if (!outcome.status) {
    std::cerr << (interrupted ? "after the interrupt: " : "") << outcome.status.error().to_string() << "\n";
    std::cerr << "partial results: " << (outcome.output_dir / "results.json").string() << "\n";
    exit_code = interrupted ? 130 : 1;
    return;
  }
  std::cout << (outcome.output_dir / "results.json").string() << "\n";
  if (profile) std::cerr << format_profile(outcome.results_json);
  if (interrupted) exit_code = 130;
}

void Commands::show_profile() {
  const auto results = read_results(run_path);
  if (!results) {
    exit_code = 2;
    return;
  }
  try {
    std::cout << format_profile(*results, profile_min_seconds);
  } catch (const std::exception& e) {  // a run's results without the provenance the table needs
    std::cerr << run_path << ": error: " << e.what() << "\n";
    exit_code = 2;
  }
}

void Commands::diff() {
  const auto first = read_results(run_path), second = read_results(other_run_path);
  if (!first || !second) {
    exit_code = 2;
    return;
  }
  bool more = false;
  std::vector<ResultDifference> found;
  try {
    found = diff_results(*first, *second, {diff_relative, diff_absolute}, std::size_t(diff_max), &more, diff_only);
  } catch (const std::invalid_argument& e) {  // an --only that is not a path
    std::cerr << "command line: error: --only " << e.what() << "\n";
    exit_code = 2;
    return;
  }
  for (const auto& d : found) {
    std::cout << d.path << ": " << d.first << " vs " << d.second;
    if (d.why == "type") std::cout << " (not the same type)";
    if (d.why == "tolerance") std::cout << " (beyond the tolerance)";
    std::cout << "\n";
  }
  if (more) std::cout << "... and more (--max " << diff_max << " shown)\n";
  std::string runs = run_path + " and " + other_run_path;
  for (std::size_t i = 0; i < diff_only.size(); ++i) runs += (i == 0 ? ", only " : ", ") + diff_only[i];
  if (found.empty()) std::cout << runs << ": the same results (provenance not compared)\n";
  else std::cout << runs << ": " << (more ? "more than " : "") << found.size()
                 << (found.size() == 1 ? " difference" : " differences") << " (provenance not compared)\n";
  exit_code = found.empty() ? 0 : 1;
}

std::optional<ValidatedGraph> Commands::load_graph(bool count_errors) {
  exit_code = 2;  // until the graph is loaded
  if (!load_plugins()) return std::nullopt;
  LoadOptions load;
  if (!parse_load_options(sets, seed, load)) return std::nullopt;
  Diagnostics d;
  ValidatedGraph g = load_and_validate(graph, load, d);
  if (!d.ok()) {
    print(d);
    if (count_errors) std::cerr << d.errors().size() << (d.errors().size() == 1 ? " error\n" : " errors\n");
    return std::nullopt;
  }
  exit_code = 0;
  return g;
}

void Commands::validate() {
  if (const auto g = load_graph(/*count_errors=*/true))
    std::cout << graph << ": ok (" << g->nodes.size() << " nodes, " << g->streams.size() << " streams)\n";
}

void Commands::nodes() {
  if (!load_plugins()) return;
  const auto& reg = NodeRegistry::instance();
  if (describe.empty()) {
    for (const auto& name : reg.names()) {
      if (json) continue;
      std::printf("%-28s %s\n", name.c_str(), reg.find(name)->contract.summary().c_str());
    }
    if (json) {
      nlohmann::json all = nlohmann::json::array();
      for (const auto& name : reg.names()) all.push_back(reg.find(name)->contract.to_json());
      std::cout << all.dump(2) << "\n";
    }
    return;
  }
  const NodeType* t = reg.find(describe);
  if (!t) {
    std::cerr << "error: unknown node type '" << describe << "'" << did_you_mean(describe, reg.names()) << "\n";
    exit_code = 2;
    return;
  }
  if (json) {
    std::cout << t->contract.to_json().dump(2) << "\n";
    return;
  }
  const Contract& c = t->contract;
  std::cout << c.type() << ": " << c.summary() << "\n";
  auto ports = [](const char* title, const std::vector<PortSpec>& list) {
    std::cout << title << ":\n";
    if (list.empty()) std::cout << "  (none)\n";
    for (const auto& p : list)
      std::printf("  %-18s %-18s %s%s\n", p.name.c_str(), p.type.c_str(), p.optional ? "(optional) " : "",
                  p.doc.c_str());
  };
  ports("inputs", c.inputs());
  ports("outputs", c.outputs());
  std::cout << "params:\n";
  if (c.params().empty()) std::cout << "  (none)\n";
  for (const auto& p : c.params()) {
    std::string range;
    if (p.min || p.max)
      range = " in [" + (p.min ? nlohmann::json(*p.min).dump() : "-inf") + ", " +
              (p.max ? nlohmann::json(*p.max).dump() : "inf") + "]";
    if (!p.choices.empty()) {
      range = " one of";
      for (const auto& ch : p.choices) range += " " + ch;
    }
    std::printf("  %-18s %-12s %-14s %s%s\n", p.name.c_str(), param_kind_name(p.kind),
                p.required() ? "(required)" : ("= " + p.default_value->dump()).c_str(), p.doc.c_str(), range.c_str());
  }
}

void Commands::dot() {
  if (const auto g = load_graph(/*count_errors=*/false)) std::cout << graph_to_dot(*g);
}

void Commands::log_info() {
  auto summary = scan_log(log);
  if (!summary) {
    std::cerr << summary.error().to_string() << "\n";
    exit_code = 2;
    return;
  }
  if (json)
    std::cout << log_summary_to_json(*summary).dump(2) << "\n";
  else
    std::cout << format_log_summary(*summary);
  if (!summary->intact()) exit_code = 1;
}

}  // namespace grounded::cli
