// seq.SomMap: maps every column of each input packet to its best-matching SOM
// node (nodes/sequence/som.h), giving one StateSequence per interaction and,
// at end of stream, the SequenceSet of all of them.
//
// The model comes from input `model` (seq.SomTrain emits it at its end of
// stream, so it arrives after the columns: they are buffered until it does)
// or from a file saved earlier (`model_path`, the experience curve's reuse).
#include <deque>
#include <filesystem>

#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/sequence/som.h"
#include "nodes/sequence/som_model_io.h"

namespace grounded::sequence {

class SomMapNode : public Node {
 public:
  static Contract contract() {
    return Contract("seq.SomMap", "Maps each input column to its best-matching SOM node: one state sequence per packet")
        .input("columns", "Any", "Spectrogram or MovementSequence packets, or a Matrix (rows are observations)")
        .optional_input("model", "SomModel", "the trained map (or give model_path)")
        .output("sequence", "StateSequence", "node ids of each packet's columns, same metadata")
        .output("sequences", "SequenceSet", "all sequences, items named <object>/<trial>, at end of stream")
        .param_string("model_path", "", "a saved SOM file to use instead of input 'model'")
        .check_params([](const nlohmann::json& params, const ParamCheckEnv& env) {
          std::vector<ParamProblem> out;
          const auto path = params.at("model_path").get<std::string>();
          if (!path.empty() && env.wired("model"))
            out.push_back({"model_path", "give either input 'model' or 'model_path', not both"});
          else if (path.empty() && !env.wired("model"))
            out.push_back({"model_path", "no SOM: wire input 'model' or set 'model_path'"});
          else if (!path.empty() && !std::filesystem::exists(env.input_path(path)))
            out.push_back({"model_path", "no file " + env.input_path(path).string()});
          return out;
        });
  }

  Status open(Context& ctx) override {
    const auto path = ctx.param<std::string>("model_path");
    if (!path.empty())
      return data::guarded(ctx, "", [&]() -> Status {
        model_ = load_som_file(ctx.input_path(path).string());
        return {};
      });
    return {};
  }

  Status process(Context& ctx) override {
    if (ctx.has("model")) model_ = ctx.input<SomModel>("model");
    if (!ctx.has("columns")) return {};
    const Packet& p = ctx.packet("columns");
    auto columns = data::observation_columns(p);
    if (!columns) return node_error(ctx, "input 'columns' " + data::columns_types_hint(p));
    pending_.push_back({std::move(*columns), p.shared_meta()});
    // One packet per timestamp on a stream: emit now only if nothing waits.
    if (model_ && pending_.size() == 1) return flush(ctx, true);
    return {};
  }

  Status close(Context& ctx) override {
    if (!pending_.empty() && !model_) return node_error(ctx, "input 'model' ended without a SOM model");
    GROUNDED_RETURN_IF_ERROR(flush(ctx, false));
    ctx.emit("sequences", std::move(set_), nullptr);
    return {};
  }

 private:
  struct Pending {
    Eigen::MatrixXd columns;
    std::shared_ptr<const Metadata> meta;
  };

  Status flush(Context& ctx, bool now) {
    while (!pending_.empty()) {
      Pending& next = pending_.front();
      const Metadata meta = next.meta ? *next.meta : Metadata{};
      const std::string item = data::item_name(meta, set_.items.size());
      GROUNDED_RETURN_IF_ERROR(data::guarded(ctx, item, [&]() -> Status {
        std::vector<int> states = map_columns(*model_, next.columns);
        set_.items.push_back(item);
        set_.meta.push_back(meta);
        set_.sequences.push_back(states);
        if (now)
          ctx.emit("sequence", data::StateSequence{std::move(states)}, next.meta);
        else
          ctx.emit_at("sequence", data::StateSequence{std::move(states)}, ctx.default_output_time("sequence"),
                      next.meta);
        return {};
      }));
      pending_.pop_front();
    }
    return {};
  }

  std::optional<SomModel> model_;
  std::deque<Pending> pending_;
  data::SequenceSet set_;
};
GROUNDED_REGISTER_NODE(SomMapNode);

}  // namespace grounded::sequence
