// The `relative_to` parameter of the file readers (io.ReadCsv, io.ReadTruth,
// io.ReadSimilarity): a relative path is relative to the graph file's folder
// (the engine's rule, Context::input_path), or to the folder grounded was
// started in — for a run folder named on the command line
// (`--set data=runs/ch5`), which the user types relative to where they are.
// Engine-facing: include only from *_node.cc files.
#pragma once

#include <filesystem>
#include <string>

#include "engine/node.h"

namespace grounded::io {

inline void add_relative_to_param(Contract& c) {
  c.param_enum("relative_to", {"graph_file", "working_directory"}, "graph_file",
               "what a relative path is relative to: the graph file's folder, or the folder grounded was started "
               "in (for a run folder named on the command line, e.g. --set data=runs/ch5)");
}

// The file named by param `param` (default "path"), resolved as `relative_to` says.
inline std::filesystem::path resolve_input_path(const Context& ctx, const std::string& param = "path") {
  const std::string given = ctx.param<std::string>(param);
  return ctx.param<std::string>("relative_to") == "working_directory" ? std::filesystem::absolute(given)
                                                                       : ctx.input_path(given);
}

}  // namespace grounded::io
