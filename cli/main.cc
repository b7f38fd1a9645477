// The `grounded` command line: run, replay, validate, nodes, dot, log, profile, diff.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "cli/commands.h"

extern "C" const char* grounded_builtin_nodes_anchor();

int main(int argc, char** argv) {
  // Referencing the anchor makes the built-in node library a real dependency.
  (void)grounded_builtin_nodes_anchor();
  CLI::App app{"grounded: data-flow graphs for robots that learn what objects are by acting on them"};
  app.require_subcommand(1);
  app.set_version_flag("--version", grounded::cli::version_text());
  grounded::cli::Commands commands;
  commands.command_line.assign(argv, argv + argc);
  commands.add_to(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return commands.exit_code;
}
