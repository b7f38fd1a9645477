// io.ReadSequences: a text file of state sequences (one per line, see
// nodes/sequence/sequence_text.h) as one SequenceSet packet (timestamp 0).
#include <fstream>
#include <sstream>

#include "engine/registry.h"
#include "nodes/data/signals.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/sequence/sequence_text.h"

namespace grounded::io {

class ReadSequencesNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.ReadSequences",
                    "Reads state sequences, one per line (integers separated by spaces or commas, optional "
                    "leading item name), as a SequenceSet")
        .output("sequences", "SequenceSet", "one sequence per line; unnamed lines are named line<N>")
        .param_string("path", std::nullopt, "text file; relative paths are relative to the graph file");
  }

  Status process(Context& ctx) override {
    ctx.stop();
    const auto path = ctx.input_path(ctx.param<std::string>("path"));
    std::ifstream in(path, std::ios::binary);
    if (!in) return node_error(ctx, "cannot open sequence file '" + path.string() + "'");
    std::ostringstream text;
    text << in.rdbuf();
    return data::guarded(ctx, path.string(), [&]() -> Status {
      sequence::SequenceText parsed = sequence::parse_sequence_text(text.str());
      data::SequenceSet set;
      for (size_t i = 0; i < parsed.sequences.size(); ++i) {
        set.items.push_back(parsed.names[i].empty() ? "line" + std::to_string(parsed.lines[i]) : parsed.names[i]);
      }
      set.sequences = std::move(parsed.sequences);
      ctx.emit_at("sequences", std::move(set), 0);
      return {};
    });
  }
};
GROUNDED_REGISTER_NODE(ReadSequencesNode);

}  // namespace grounded::io
