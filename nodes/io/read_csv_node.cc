// io.ReadCsv: a numeric CSV file as one Matrix packet (timestamp 0).
#include "engine/registry.h"
#include "nodes/io/csv.h"
#include "nodes/io/input_path_param.h"

namespace grounded::io {

class ReadCsvNode : public Node {
 public:
  static Contract contract() {
    Contract c("io.ReadCsv", "Reads a numeric CSV file (optional header row and item-name column) as a Matrix");
    c.output("table", "Matrix", "the file's numbers; rows are items")
        .param_string("path", std::nullopt, "CSV file; relative paths are relative to the graph file (see relative_to)")
        .param_bool("header", true, "the first row holds column names");
    add_relative_to_param(c);
    return c;
  }

  Status process(Context& ctx) override {
    const auto path = resolve_input_path(ctx);
    ctx.emit_at("table", read_csv_table(path.string(), ctx.param<bool>("header")), 0);
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(ReadCsvNode);

}  // namespace grounded::io
