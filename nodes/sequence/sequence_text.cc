#include "nodes/sequence/sequence_text.h"

#include <climits>
#include <stdexcept>

namespace grounded::sequence {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

[[noreturn]] void fail(int line, std::size_t column, const std::string& what) {
  throw std::invalid_argument("line " + std::to_string(line) + ", column " + std::to_string(column + 1) + ": " +
                              what);
}

// Parses one line (without its '\n'); `line` is its 1-based number.
void parse_line(std::string_view text, int line, SequenceText& out) {
  std::size_t p = 0;
  while (p < text.size() && is_blank(text[p])) ++p;
  if (p == text.size() || text[p] == '#') return;

  std::string name;
  if (!is_digit(text[p]) && text[p] != '-' && text[p] != '+' && text[p] != ',') {
    const std::size_t start = p;
    while (p < text.size() && !is_blank(text[p]) && text[p] != ',') ++p;
    name = std::string(text.substr(start, p - start));
    if (name.size() > 1 && name.back() == ':') name.pop_back();
    while (p < text.size() && is_blank(text[p])) ++p;
    if (p < text.size() && text[p] == ',') {
      ++p;  // "name, 1, 2": the comma after the name is a separator
      while (p < text.size() && is_blank(text[p])) ++p;
      if (p == text.size()) fail(line, p, "expected a state after ','");
    }
  }

  std::vector<int> states;
  while (p < text.size()) {
    const std::size_t start = p;
    if (text[p] == ',') fail(line, p, "empty value between commas");
    while (p < text.size() && !is_blank(text[p]) && text[p] != ',') ++p;
    const std::string_view token = text.substr(start, p - start);
    if (token[0] == '-' && token.size() > 1 && is_digit(token[1])) {
      fail(line, start, "negative state " + std::string(token) + " (states are SOM node ids, >= 0)");
    }
    long long value = 0;
    for (char c : token) {
      if (!is_digit(c)) fail(line, start, "expected a state (non-negative integer), got '" + std::string(token) + "'");
      value = value * 10 + (c - '0');
      if (value > INT_MAX) fail(line, start, "state " + std::string(token) + " does not fit in an int");
    }
    states.push_back(static_cast<int>(value));
    // Separator: blanks, or one comma with optional blanks around it.
    while (p < text.size() && is_blank(text[p])) ++p;
    if (p < text.size() && text[p] == ',') {
      ++p;
      while (p < text.size() && is_blank(text[p])) ++p;
      if (p == text.size()) fail(line, p, "expected a state after ','");
    }
  }
  out.names.push_back(std::move(name));
  out.sequences.push_back(std::move(states));
  out.lines.push_back(line);
}

}  // namespace

SequenceText parse_sequence_text(std::string_view text) {
  SequenceText out;
  int line = 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    parse_line(text.substr(start, end - start), line, out);
    if (end == text.size()) break;
    start = end + 1;
    ++line;
  }
  return out;
}

}  // namespace grounded::sequence
