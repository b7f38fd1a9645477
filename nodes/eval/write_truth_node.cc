// eval.WriteTruth: the human labels of a run saved as CSV (item,class), so that
// a later graph evaluates on the same labels with io.ReadTruth. An eval node
// because only eval.* nodes may read ground truth; it writes a file and feeds
// nothing back into the graph. The last packet wins (a session may refine its
// truth as objects come in); the file is written at end of stream.
#include <filesystem>

#include "engine/registry.h"
#include "nodes/data/table.h"
#include "nodes/io/csv.h"

namespace grounded::eval {

class WriteTruthNode : public Node {
 public:
  static Contract contract() {
    return Contract("eval.WriteTruth", "Saves ground-truth labels as CSV (item,class) for io.ReadTruth")
        .input("truth", "TruthLabels", "the labels to save; the last packet is written")
        .param_string("path", std::nullopt, "output file; relative paths resolve under the run's output folder");
  }

  Status process(Context& ctx) override {
    truth_ = ctx.input<data::TruthLabels>("truth");
    return {};
  }

  Status close(Context& ctx) override {
    if (!truth_) return node_error(ctx, "input 'truth' carried no labels");
    const std::string path = ctx.param<std::string>("path");
    const auto full = ctx.output_path(path);
    try {
      if (full.has_parent_path()) std::filesystem::create_directories(full.parent_path());
      io::write_text_file(full.string(), io::format_csv_truth(*truth_));
    } catch (const std::invalid_argument& e) {
      return node_error(ctx, e.what());
    }
    ctx.result() = {{"file", path}, {"items", truth_->items.size()}};
    return {};
  }

 private:
  std::optional<data::TruthLabels> truth_;
};
GROUNDED_REGISTER_NODE(WriteTruthNode);

}  // namespace grounded::eval
