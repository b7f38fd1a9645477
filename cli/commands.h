// Subcommands of the `grounded` executable; each is a thin shell over the
// engine (engine/graph_runner.h) and the registries.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/graph_validate.h"

namespace grounded::cli {

std::string version_text();

struct Commands {
  std::vector<std::string> command_line;
  int exit_code = 0;

  void add_to(CLI::App& app);

 private:
  // Shared options.
  std::string graph;
  std::vector<std::string> sets;
  std::vector<std::string> plugins;
  std::string out;
  std::string record;
  std::vector<std::string> record_streams;
  std::string log;
  std::string hal;  // run --hal BINDING[:ARG]
  // Results are identical for any count, so use every core unless told otherwise.
  int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 256u));
  std::optional<std::string> seed;  // --seed as given (checked by parse_load_options)
  std::string describe;
  bool json = false;
  bool quiet = false;
  bool allow_divergence = false;  // replay: a command divergence is a warning
  bool profile = false;           // run/replay: print the run's profile at the end
  std::string run_path;           // profile: a run folder or its results.json
  double profile_min_seconds = 0.05;
  std::string other_run_path;     // diff: the second run
  double diff_relative = 0, diff_absolute = 0;
  int diff_max = 20;
  std::vector<std::string> diff_only;  // diff: compare these parts alone

  void run(bool replay);
  void validate();
  void nodes();
  void dot();
  void log_info();
  void show_profile();
  void diff();
  bool load_plugins();
  // The graph of `graph` with --plugin, --set and --seed, validated; nullopt (exit code 2) after
  // printing every error (and, with `count_errors`, how many).
  std::optional<ValidatedGraph> load_graph(bool count_errors);
};

}  // namespace grounded::cli
