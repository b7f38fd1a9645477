// learn.Pca: principal components of all `samples` rows (nodes/learn/pca.h),
// fitted at end of stream; projects the samples and, if wired, the `queries`.
#include "engine/registry.h"
#include "nodes/data/signals_node_util.h"
#include "nodes/learn/pca.h"

namespace grounded::learn {

class PcaNode : public Node {
 public:
  static Contract contract() {
    return Contract("learn.Pca", "PCA (scikit-learn conventions) fitted on all sample rows; projects samples and queries")
        .input("samples", "Matrix", "rows are samples (e.g. flattened depth crops); packets are stacked")
        .optional_input("queries", "Matrix", "rows projected with the fitted components")
        .output("projected", "Matrix", "samples in component coordinates, columns pc1..pck")
        .output("projected_queries", "Matrix", "queries in component coordinates")
        .param_int("components", 0, "components to keep; 0: by variance_fraction", 0, 1e9)
        .param_float("variance_fraction", 0.0,
                     "with components 0: the fewest components explaining more than this; 0: all", 0.0, 1.0);
  }

  Status process(Context& ctx) override {
    for (const char* port : {"samples", "queries"}) {
      if (!ctx.has(port)) continue;
      const std::string err = (std::string(port) == "samples" ? samples_ : queries_).add(ctx.packet(port));
      if (!err.empty()) return node_error(ctx, "input '" + std::string(port) + "': " + err);
    }
    return {};
  }

  Status close(Context& ctx) override {
    PcaOptions o;
    o.components = ctx.param<int>("components");
    o.variance_fraction = ctx.param<double>("variance_fraction");
    return data::guarded(ctx, "samples", [&]() -> Status {
      const PcaModel model = fit_pca(samples_.values(), o);
      std::vector<std::string> columns;
      for (Eigen::Index k = 0; k < model.components.cols(); ++k) columns.push_back("pc" + std::to_string(k + 1));
      ctx.result() = {{"components", model.components.cols()},
                      {"explained_variance", std::vector<double>(model.explained_variance.begin(),
                                                                 model.explained_variance.end())},
                      {"explained_variance_ratio", std::vector<double>(model.explained_variance_ratio.begin(),
                                                                       model.explained_variance_ratio.end())}};
      ctx.emit("projected", data::Table{pca_transform(model, samples_.values()), columns, samples_.names()}, nullptr);
      if (!queries_.empty()) {
        Eigen::MatrixXd q;
        GROUNDED_RETURN_IF_ERROR(data::guarded(ctx, "queries", [&]() -> Status {
          q = pca_transform(model, queries_.values());
          return {};
        }));
        ctx.emit("projected_queries", data::Table{std::move(q), columns, queries_.names()}, nullptr);
      }
      return {};
    });
  }

 private:
  data::RowBuffer samples_, queries_;
};
GROUNDED_REGISTER_NODE(PcaNode);

}  // namespace grounded::learn
