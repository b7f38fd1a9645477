// The CSV reader and writers (nodes/io/csv.h) directly: what io.ReadCsv, io.WriteCsv and the
// truth files rest on. Every error names the file, the line and, for a cell, its column.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "nodes/io/csv.h"
#include "tests/error_of.h"

namespace grounded::io {
namespace {

std::string error_of(const std::string& text, bool header = true) {
  return grounded::testing::error_of<std::invalid_argument>([&] { (void)parse_csv_table(text, "t.csv", header); });
}

TEST(Csv, AHeaderAndAColumnOfItemNames) {
  const data::Table t = parse_csv_table("item,f1,f2\ncup/0,0.5,25\r\n\"bowl, white\"/1,1e-3,-2\n", "t.csv", true);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"f1", "f2"}));
  EXPECT_EQ(t.rows, (std::vector<std::string>{"cup/0", "bowl, white/1"}));
  ASSERT_EQ(t.values.rows(), 2);
  ASSERT_EQ(t.values.cols(), 2);
  EXPECT_EQ(t.values(0, 0), 0.5);
  EXPECT_EQ(t.values(0, 1), 25);
  EXPECT_EQ(t.values(1, 0), 1e-3);
  EXPECT_EQ(t.values(1, 1), -2);
}

TEST(Csv, NumbersOnlyWithoutAHeader) {
  const data::Table t = parse_csv_table("1,2\n\n3,+4\n", "t.csv", false);  // blank lines are skipped
  EXPECT_TRUE(t.columns.empty());
  EXPECT_TRUE(t.rows.empty());
  ASSERT_EQ(t.values.rows(), 2);
  EXPECT_EQ(t.values(1, 1), 4);
}

TEST(Csv, QuotesAndNewlinesInsideACell) {
  const data::Table t = parse_csv_table("item,x\n\"say \"\"hi\"\"\",1\n\"two\nlines\",2\nlast,3\n", "t.csv", true);
  EXPECT_EQ(t.rows, (std::vector<std::string>{"say \"hi\"", "two\nlines", "last"}));
  EXPECT_EQ(error_of("item,x\nlast,y\n"), "t.csv:2:6: column 'x': 'y' is not a number");
  // The line count goes on past a cell that spans two lines.
  EXPECT_EQ(error_of("item,x\n\"two\nlines\",2\nlast,y\n"), "t.csv:4:6: column 'x': 'y' is not a number");
}

TEST(Csv, WritesWhatItReadsBackExactly) {
  data::Table t;
  t.columns = {"a", "b,c"};
  t.rows = {"x/0", "y \"q\"/1"};
  t.values.resize(2, 2);
  t.values << 0.1, 1.0 / 3.0, -1e-300, 12345678901234567.0;
  const std::string text = format_csv_table(t);
  const data::Table back = parse_csv_table(text, "t.csv", true);
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(back.values, t.values);  // bit for bit: the shortest round-trip form
}

TEST(Csv, BadInputNamesFileLineAndColumn) {
  EXPECT_EQ(error_of(""), "t.csv: empty CSV file");
  EXPECT_EQ(error_of("\n\n"), "t.csv: empty CSV file");
  EXPECT_EQ(error_of("item,label\n"), "t.csv:1: a header and no rows");
  EXPECT_EQ(error_of("\nitem,label\n"), "t.csv:2: a header and no rows");
  EXPECT_EQ(error_of("item,label\na/0,1\nb/0\n"), "t.csv:3: row has 1 cells, expected 2");
  EXPECT_EQ(error_of("a,b,c\nx/0,1\n"), "t.csv:1: header has 3 names but rows have 2 cells");
  EXPECT_EQ(error_of("item,label\na/0,\n"), "t.csv:2:5: column 'label': '' is not a number");
  EXPECT_EQ(error_of("1,2\n3,x\n", false), "t.csv:2:3: column 2: 'x' is not a number");
  EXPECT_EQ(error_of("item,x\na,nan\n"), "t.csv:2:3: non-finite value 'nan'");
  EXPECT_EQ(error_of("item,x\na,1e999\n"), "t.csv:2:3: non-finite value '1e999'");  // past the doubles
  EXPECT_EQ(parse_csv_table("item,x\na,1e-999\n", "t.csv", true).values(0, 0), 0.0);     // rounds to zero
  EXPECT_EQ(error_of("item,x\n\"a,1\n"), "t.csv:3: unterminated quoted cell");
  EXPECT_THROW(read_csv_table("/nonexistent/t.csv", true), std::invalid_argument);
}

TEST(Csv, LabelsAndTruthFiles) {
  data::Labels l;
  l.items = {"cup", "bowl"};
  l.labels = {1, -1};
  EXPECT_EQ(format_csv_labels(l), "item,label\ncup,1\nbowl,-1\n");
  data::TruthLabels truth;
  truth.items = {"cup", "cup/flipped"};
  truth.classes = {"container", "non-container"};
  EXPECT_EQ(format_csv_truth(truth), "item,class\ncup,container\ncup/flipped,non-container\n");
  truth.classes.pop_back();
  EXPECT_THROW(format_csv_truth(truth), std::invalid_argument);
}

}  // namespace
}  // namespace grounded::io
