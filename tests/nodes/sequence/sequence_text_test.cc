#include "nodes/sequence/sequence_text.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace grounded::sequence {
namespace {

using V = std::vector<int>;

std::string error_of(const std::string& text) {
  try {
    parse_sequence_text(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SequenceText, SpacesCommasNamesCommentsAndBlankLines) {
  const SequenceText t = parse_sequence_text(
      "# behaviour drop_block, audio\n"
      "3 3 4 12\n"
      "\n"
      "bucket_03: 1,2, 3 ,4\r\n"
      "  flower-pot\t7\t7 8\n"
      "empty_one\n"
      "trial9, 5, 6\n"
      "0");
  ASSERT_EQ(t.sequences.size(), 6u);
  EXPECT_EQ(t.sequences[0], (V{3, 3, 4, 12}));
  EXPECT_EQ(t.names[0], "");
  EXPECT_EQ(t.sequences[1], (V{1, 2, 3, 4}));
  EXPECT_EQ(t.names[1], "bucket_03");
  EXPECT_EQ(t.sequences[2], (V{7, 7, 8}));
  EXPECT_EQ(t.names[2], "flower-pot");
  EXPECT_EQ(t.sequences[3], V{});
  EXPECT_EQ(t.names[3], "empty_one");
  EXPECT_EQ(t.sequences[4], (V{5, 6}));
  EXPECT_EQ(t.names[4], "trial9");
  EXPECT_EQ(t.sequences[5], (V{0}));
  EXPECT_EQ(t.lines, (std::vector<int>{2, 4, 5, 6, 7, 8}));
  EXPECT_TRUE(parse_sequence_text("").sequences.empty());
  EXPECT_TRUE(parse_sequence_text("\n\n# only comments\n").sequences.empty());
}

TEST(SequenceText, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of("1 2 3\n4 x5 6\n"), "line 2, column 3: expected a state (non-negative integer), got 'x5'");
  EXPECT_EQ(error_of("1,,2"), "line 1, column 3: empty value between commas");
  EXPECT_EQ(error_of("1, 2,"), "line 1, column 6: expected a state after ','");
  EXPECT_EQ(error_of("a 1 -4"), "line 1, column 5: negative state -4 (states are SOM node ids, >= 0)");
  EXPECT_EQ(error_of("\n\n 99999999999"), "line 3, column 2: state 99999999999 does not fit in an int");
  EXPECT_EQ(error_of("name 1 2 name2"), "line 1, column 10: expected a state (non-negative integer), got 'name2'");
  EXPECT_EQ(error_of(", 1"), "line 1, column 1: empty value between commas");
}

}  // namespace
}  // namespace grounded::sequence
