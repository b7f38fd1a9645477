// seq.SomTrain: trains one self-organising map on the columns of every input
// packet (nodes/sequence/som.h), buffered until end of stream; emits the model
// once, in close(), and optionally saves it (som_model_io.h format).
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/sequence/som.h"
#include "nodes/sequence/som_model_io.h"

namespace grounded::sequence {

class SomTrainNode : public Node {
 public:
  static Contract contract() {
    return Contract("seq.SomTrain", "Trains a 2-D self-organising map on a seeded sample of all input columns")
        .input("columns", "Any",
               "Spectrogram or MovementSequence packets (columns are observations), or a Matrix (rows are)")
        .output("model", "SomModel", "the trained map, once, at end of stream")
        .param_int("rows", 6, "grid rows", 1, 1000)
        .param_int("cols", 6, "grid columns", 1, 1000)
        .param_float("sample_fraction", 0.05, "fraction of all columns drawn to train on (thesis: 5%)", 0.0, 1.0)
        .param_int("epochs", 10, "passes over the drawn columns", 1, 100000)
        .param_float("learning_rate", 0.5, "initial learning rate eta0", 0.0)
        .param_float("sigma", 0.0, "initial neighbourhood radius (grid units); 0: max(rows, cols) / 2", 0.0)
        .param_int("seed", -1, "sampling and initialisation seed; -1 derives it from the graph seed", -1, 9.0e18)
        .param_string("save", "", "if set, also write the model to this file under the run's output folder");
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("columns");
    auto columns = data::observation_columns(p);
    if (!columns) return node_error(ctx, "input 'columns' " + data::columns_types_hint(p));
    if (!inputs_.empty() && columns->rows() != inputs_.front().rows())
      return node_error(ctx, data::item_name(p.meta(), inputs_.size()) + ": " + std::to_string(columns->rows()) +
                                 " values per column, earlier inputs had " + std::to_string(inputs_.front().rows()));
    inputs_.push_back(std::move(*columns));
    return {};
  }

  Status close(Context& ctx) override {
    if (inputs_.empty()) return node_error(ctx, "no input columns to train the map on");
    SomOptions o;
    o.rows = ctx.param<int>("rows");
    o.cols = ctx.param<int>("cols");
    o.sample_fraction = ctx.param<double>("sample_fraction");
    o.epochs = ctx.param<int>("epochs");
    o.learning_rate = ctx.param<double>("learning_rate");
    o.sigma = ctx.param<double>("sigma");
    o.seed = data::seed_param(ctx);
    return data::guarded(ctx, "", [&]() -> Status {
      SomModel model = train_som(std::span<const Eigen::MatrixXd>(inputs_), o);
      Eigen::Index total = 0;
      for (const auto& m : inputs_) total += m.cols();
      ctx.result() = {{"rows", model.rows}, {"cols", model.cols}, {"dim", model.dim()}, {"columns", total}};
      const auto save = ctx.param<std::string>("save");
      if (!save.empty()) {
        save_som_file(model, ctx.output_path(save).string());
        ctx.result()["file"] = save;
      }
      ctx.emit("model", std::move(model));
      return {};
    });
  }

 private:
  std::vector<Eigen::MatrixXd> inputs_;
};
GROUNDED_REGISTER_NODE(SomTrainNode);

}  // namespace grounded::sequence
