// io.ReadCsv: a numeric CSV file as one Matrix packet (timestamp 0).
#include "engine/registry.h"
#include "nodes/io/csv.h"

namespace grounded::io {

class ReadCsvNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.ReadCsv", "Reads a numeric CSV file (optional header row and item-name column) as a Matrix")
        .output("table", "Matrix", "the file's numbers; rows are items")
        .param_string("path", std::nullopt, "CSV file; relative paths are relative to the graph file")
        .param_bool("header", true, "the first row holds column names");
  }

  Status process(Context& ctx) override {
    const auto path = ctx.input_path(ctx.param<std::string>("path"));
    ctx.emit_at("table", read_csv_table(path.string(), ctx.param<bool>("header")), 0);
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(ReadCsvNode);

}  // namespace grounded::io
