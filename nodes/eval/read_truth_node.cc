// io.ReadTruth: human labels from a CSV file (columns item,class) as
// TruthLabels, so a user can evaluate their own clustering with eval.* nodes.
// Lives with the eval family because only eval.* nodes may read its output.
#include <fstream>
#include <set>
#include <sstream>

#include "engine/registry.h"
#include "nodes/data/table.h"
#include "nodes/io/input_path_param.h"

namespace grounded::eval {
namespace {

// One CSV record: comma separated, RFC 4180 double quotes ("" inside quotes).
std::vector<std::string> split_record(const std::string& line, const std::string& where) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cells.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else if (ch != '\r') {
      cells.back() += ch;
    }
  }
  if (quoted) throw std::invalid_argument(where + ": unclosed quote");
  return cells;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

// Parses `text` (named `name` in errors) into TruthLabels. With a header the
// columns named "item" and "class" are used (else the first two).
data::TruthLabels parse_truth_csv(const std::string& text, const std::string& name, bool header) {
  data::TruthLabels out;
  std::istringstream in(text);
  std::string line;
  size_t item_col = 0, class_col = 1;
  std::set<std::string> seen;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string where = name + ":" + std::to_string(line_no);
    if (trim(line).empty()) continue;
    auto cells = split_record(line, where);
    for (auto& c : cells) c = trim(c);
    if (header && line_no == 1) {
      const auto find = [&](const char* col) { return size_t(std::find(cells.begin(), cells.end(), col) - cells.begin()); };
      if (find("item") < cells.size() && find("class") < cells.size()) item_col = find("item"), class_col = find("class");
      continue;
    }
    if (cells.size() <= std::max(item_col, class_col))
      throw std::invalid_argument(where + ": expected columns item,class, got " + std::to_string(cells.size()) +
                                  " cell(s)");
    const std::string& item = cells[item_col];
    const std::string& cls = cells[class_col];
    if (item.empty()) throw std::invalid_argument(where + ": empty item name");
    if (cls.empty()) throw std::invalid_argument(where + ": item '" + item + "' has an empty class");
    if (!seen.insert(item).second) throw std::invalid_argument(where + ": item '" + item + "' appears twice");
    out.items.push_back(item);
    out.classes.push_back(cls);
  }
  if (out.items.empty()) throw std::invalid_argument(name + ": no items (expected rows item,class)");
  return out;
}

class ReadTruthNode : public Node {
 public:
  static Contract contract() {
    Contract c("io.ReadTruth", "Reads human labels (CSV columns item,class) as ground truth for eval.* nodes");
    c.output("truth", "TruthLabels", "the class of each item; readable only by eval.* nodes")
        .param_string("path", std::nullopt, "CSV file; relative paths are relative to the graph file (see relative_to)")
        .param_bool("header", true, "the first row holds column names (item,class are looked up by name)");
    io::add_relative_to_param(c);
    return c;
  }

  Status process(Context& ctx) override {
    const auto path = io::resolve_input_path(ctx);
    std::ifstream file(path, std::ios::binary);
    if (!file) return node_error(ctx, "cannot open truth file " + path.string());
    std::stringstream text;
    text << file.rdbuf();
    try {
      ctx.emit_at("truth", parse_truth_csv(text.str(), path.string(), ctx.param<bool>("header")), 0);
    } catch (const std::invalid_argument& e) {
      return node_error(ctx, e.what());
    }
    ctx.stop();
    return {};
  }
};
GROUNDED_REGISTER_NODE(ReadTruthNode);

}  // namespace grounded::eval
