// io.WriteCsv: writes each Matrix / Labels / LabelSet packet to a CSV file.
#include "engine/registry.h"
#include "nodes/data/table.h"
#include "nodes/io/csv.h"

namespace grounded::io {

class WriteCsvNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.WriteCsv",
                    "Writes a Matrix, Labels (columns item,label) or LabelSet to CSV under the run's output folder")
        .input("in", "Any", "a Matrix, Labels or LabelSet stream")
        .param_string("path", std::nullopt,
                      "output file; relative paths resolve under the run's output folder. With several packets, "
                      "later ones are written to <stem>-<n><ext>");
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("in");
    std::string text;
    if (p.holds<data::Table>())
      text = format_csv_table(p.get<data::Table>());
    else if (p.holds<data::Labels>())
      text = format_csv_labels(p.get<data::Labels>());
    else if (p.holds<data::LabelSet>())
      text = format_label_set(p.get<data::LabelSet>());
    else
      return node_error(ctx, "cannot write a " + p.type().name + " as CSV (Matrix, Labels or LabelSet only)");
    std::filesystem::path path = ctx.param<std::string>("path");
    if (count_ > 0)
      path = path.parent_path() / (path.stem().string() + "-" + std::to_string(count_) + path.extension().string());
    const auto full = ctx.output_path(path.string());
    if (full.has_parent_path()) std::filesystem::create_directories(full.parent_path());
    write_text_file(full.string(), text);
    files_.push_back(path.string());
    ++count_;
    return {};
  }

  Status close(Context& ctx) override {
    ctx.result() = {{"files", files_}};
    return {};
  }

 private:
  static std::string format_label_set(const data::LabelSet& s) {
    data::Table t;
    t.rows = s.items;
    t.columns = s.names;
    t.values.resize(Eigen::Index(s.items.size()), Eigen::Index(s.names.size()));
    for (size_t c = 0; c < s.names.size(); ++c)
      for (size_t r = 0; r < s.items.size(); ++r) t.values(Eigen::Index(r), Eigen::Index(c)) = s.labelings[c][r];
    return format_csv_table(t);
  }

  int count_ = 0;
  std::vector<std::string> files_;
};
GROUNDED_REGISTER_NODE(WriteCsvNode);

}  // namespace grounded::io
