// io.AppendCsv: the rows of every Matrix packet of a stream in ONE long CSV,
// each row prefixed with the interaction it came from (the packet's
// metadata) and its row index within the packet. io.WriteCsv writes one file
// per packet and loses the metadata; a per-trial series (e.g. the
// dependency-edge count of every window of every chapter-6 trial) needs both
// in one table to be plotted by object.
#include <optional>

#include "engine/registry.h"
#include "nodes/data/table.h"
#include "nodes/io/csv.h"

namespace grounded::io {

class AppendCsvNode : public Node {
 public:
  static Contract contract() {
    return Contract("io.AppendCsv",
                    "Writes the rows of every Matrix packet into one CSV: item, object, trial, block, behaviour, "
                    "row, then the matrix's columns")
        .input("in", "Matrix", "a Matrix stream; every packet must have the same number of columns")
        .param_string("path", std::nullopt,
                      "output file, written at end of stream; relative paths resolve under the run's output folder");
  }

  Status process(Context& ctx) override {
    const Packet& p = ctx.packet("in");
    const data::Table& t = p.get<data::Table>();
    if (t.values.rows() == 0) {  // e.g. a trial shorter than one window: nothing to write, any width
      ++packets_;
      return {};
    }
    if (!columns_) {
      columns_ = t.values.cols();
      names_ = t.columns;
    } else if (t.values.cols() != *columns_) {
      return node_error(ctx, "packet " + std::to_string(packets_) + " (" + item_of(p.meta()) + ") has " +
                                 std::to_string(t.values.cols()) + " columns, the first had " +
                                 std::to_string(*columns_));
    }
    // One row per matrix row; the numbers go through format_csv_table so they round-trip exactly.
    data::Table numbers;
    numbers.values = t.values;
    const std::string body = format_csv_table(numbers);
    const Metadata& m = p.meta();
    const std::string prefix = quote(item_of(m)) + "," + quote(m.object) + "," +
                               (m.trial >= 0 ? std::to_string(m.trial) : std::string()) + "," + quote(m.block) + "," +
                               quote(m.behaviour) + ",";
    size_t row = 0, start = 0;
    while (start < body.size()) {
      const size_t end = body.find('\n', start);
      text_ += prefix + std::to_string(row++) + (*columns_ > 0 ? "," + body.substr(start, end - start) : "") + "\n";
      start = end + 1;
    }
    rows_ += row;
    ++packets_;
    return {};
  }

  Status close(Context& ctx) override {
    std::string header = "item,object,trial,block,behaviour,row";
    for (Eigen::Index c = 0; c < columns_.value_or(0); ++c)
      header += "," + quote(size_t(c) < names_.size() ? names_[size_t(c)] : "c" + std::to_string(c));
    const std::string path = ctx.param<std::string>("path");
    const auto full = ctx.output_path(path);
    if (full.has_parent_path()) std::filesystem::create_directories(full.parent_path());
    write_text_file(full.string(), header + "\n" + text_);
    ctx.result() = {{"file", path}, {"packets", packets_}, {"rows", rows_}};
    return {};
  }

 private:
  // "<object>/<trial>" as the other nodes name items (data::item_name), without the index fallback.
  static std::string item_of(const Metadata& m) {
    if (m.object.empty()) return {};
    return m.trial >= 0 ? m.object + "/" + std::to_string(m.trial) : m.object;
  }
  static std::string quote(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
  }

  std::optional<Eigen::Index> columns_;
  std::vector<std::string> names_;
  std::string text_;
  size_t packets_ = 0, rows_ = 0;
};
GROUNDED_REGISTER_NODE(AppendCsvNode);

}  // namespace grounded::io
