// Text form of a set of state sequences, read by the io.ReadSequences node.
//
// One sequence per line: an optional leading item name, then the states as
// non-negative decimal integers separated by spaces/tabs or by commas (with
// optional spaces around them). The name is the first token when it does not
// start with a digit or a sign; it ends at the first space, tab or comma, and
// a trailing ':' is dropped ("bucket_03: 4 4 5" names the line "bucket_03").
// A name with no states is an empty sequence. Blank lines and lines whose
// first non-blank character is '#' are skipped. "\r\n" line ends are accepted.
//
// Errors throw std::invalid_argument naming the 1-based line and column:
// "line 3, column 7: expected a state (non-negative integer), got 'x4'",
// "line 2, column 5: empty value between commas", "line 9, column 1: state
// 99999999999 does not fit in an int". Pure function.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace grounded::sequence {

struct SequenceText {
  std::vector<std::string> names;           // "" where a line has none
  std::vector<std::vector<int>> sequences;  // one per non-blank, non-comment line
  std::vector<int> lines;                   // 1-based source line of each sequence
};

SequenceText parse_sequence_text(std::string_view text);

}  // namespace grounded::sequence
