#include "nodes/io/csv.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace grounded::io {
namespace {

struct Cell {
  std::string text;
  int column;  // 1-based character column where the cell starts
};

std::vector<std::vector<Cell>> split(const std::string& text, const std::string& name, std::vector<int>& line_of) {
  std::vector<std::vector<Cell>> rows;
  std::vector<Cell> row;
  std::string cell;
  bool quoted = false, any = false;
  int line = 1, col = 1, cell_col = 1, row_line = 1;
  auto end_cell = [&] {
    row.push_back({cell, cell_col});
    cell.clear();
    any = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
        col += 2;
        continue;
      }
      if (c == '"') quoted = false;
      else cell += c;
      if (c == '\n') { ++line; col = 1; } else ++col;
      continue;
    }
    if (c == '"' && cell.empty()) { quoted = true; any = true; ++col; continue; }
    if (c == ',') { end_cell(); ++col; cell_col = col; continue; }
    if (c == '\r') { ++col; continue; }
    if (c == '\n') {
      if (any || !cell.empty() || !row.empty()) {
        end_cell();
        rows.push_back(std::move(row));
        line_of.push_back(row_line);
        row.clear();
      }
      ++line;
      col = 1;
      cell_col = 1;
      row_line = line;
      continue;
    }
    cell += c;
    any = true;
    ++col;
  }
  if (quoted) throw std::invalid_argument(name + ":" + std::to_string(line) + ": unterminated quoted cell");
  if (any || !cell.empty() || !row.empty()) {
    end_cell();
    rows.push_back(std::move(row));
    line_of.push_back(row_line);
  }
  return rows;
}

bool parse_number(const std::string& s, double& out) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  if (b == e) return false;
  const char* first = s.data() + b;
  if (*first == '+') ++first;
  const auto r = std::from_chars(first, s.data() + e, out);
  if (r.ec == std::errc::result_out_of_range && r.ptr == s.data() + e) {
    // A number past the doubles (1e999, 1e-999): strtod gives what it rounds to, +-inf (then
    // refused as non-finite) or the nearest subnormal or zero, where from_chars gives up.
    out = std::strtod(std::string(first, s.data() + e).c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc() && r.ptr == s.data() + e;
}

}  // namespace

data::Table parse_csv_table(const std::string& text, const std::string& name, bool header) {
  std::vector<int> line_of;
  auto rows = split(text, name, line_of);
  if (rows.empty()) throw std::invalid_argument(name + ": empty CSV file");
  // A header alone would read as a table of no rows whose names column cannot be told (it is
  // found from the first row's first cell), and the error would surface far downstream.
  if (header && rows.size() == 1)
    throw std::invalid_argument(name + ":" + std::to_string(line_of[0]) + ": a header and no rows");
  data::Table t;
  size_t first = 0;
  if (header) {
    for (auto& c : rows[0]) t.columns.push_back(c.text);
    first = 1;
  }
  // A first column of names: its first data cell is not a number.
  bool names = false;
  if (rows.size() > first) {
    double v;
    names = !parse_number(rows[first][0].text, v);
  }
  const size_t width = rows[first < rows.size() ? first : 0].size();
  const size_t n_rows = rows.size() - first;
  const size_t n_cols = width - (names ? 1 : 0);
  if (header && t.columns.size() != width)
    throw std::invalid_argument(name + ":" + std::to_string(line_of[0]) + ": header has " +
                                std::to_string(t.columns.size()) + " names but rows have " + std::to_string(width) +
                                " cells");
  if (names && header) t.columns.erase(t.columns.begin());
  t.values.resize(Eigen::Index(n_rows), Eigen::Index(n_cols));
  for (size_t r = 0; r < n_rows; ++r) {
    const auto& row = rows[first + r];
    const std::string where = name + ":" + std::to_string(line_of[first + r]);
    if (row.size() != width)
      throw std::invalid_argument(where + ": row has " + std::to_string(row.size()) + " cells, expected " +
                                  std::to_string(width));
    if (names) t.rows.push_back(row[0].text);
    for (size_t c = 0; c < n_cols; ++c) {
      const Cell& cell = row[c + (names ? 1 : 0)];
      double v = 0;
      if (!parse_number(cell.text, v))
        throw std::invalid_argument(where + ":" + std::to_string(cell.column) + ": column " +
                                    (header ? "'" + t.columns[c] + "'" : std::to_string(c + 1)) + ": '" + cell.text +
                                    "' is not a number");
      if (!std::isfinite(v))
        throw std::invalid_argument(where + ":" + std::to_string(cell.column) + ": non-finite value '" + cell.text + "'");
      t.values(Eigen::Index(r), Eigen::Index(c)) = v;
    }
  }
  return t;
}

data::Table read_csv_table(const std::string& path, bool header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_csv_table(buffer.str(), path, header);
}

namespace {
std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}
}  // namespace

std::string format_csv_table(const data::Table& t) {
  std::string out;
  const bool names = !t.rows.empty();
  if (!t.columns.empty()) {
    if (names) out += "item,";
    for (size_t c = 0; c < t.columns.size(); ++c) out += (c ? "," : "") + quote(t.columns[c]);
    out += "\n";
  }
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    if (names) out += quote(t.rows[size_t(r)]) + ",";
    for (Eigen::Index c = 0; c < t.values.cols(); ++c) out += (c ? "," : "") + number(t.values(r, c));
    out += "\n";
  }
  return out;
}

std::string format_csv_labels(const data::Labels& l) {
  std::string out = "item,label\n";
  for (size_t i = 0; i < l.labels.size(); ++i)
    out += (l.items.empty() ? std::to_string(i) : quote(l.items[i])) + "," + std::to_string(l.labels[i]) + "\n";
  return out;
}

std::string format_csv_truth(const data::TruthLabels& t) {
  if (t.items.size() != t.classes.size())
    throw std::invalid_argument("truth: " + std::to_string(t.items.size()) + " items but " +
                                std::to_string(t.classes.size()) + " classes");
  std::string out = "item,class\n";
  for (size_t i = 0; i < t.items.size(); ++i) out += quote(t.items[i]) + "," + quote(t.classes[i]) + "\n";
  return out;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path + ": cannot write file");
  out << text;
  if (!out) throw std::invalid_argument(path + ": write failed");
}

}  // namespace grounded::io
