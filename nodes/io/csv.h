// CSV reading and writing for numeric tables (RFC 4180 quoting; comma
// separated; an optional header row of names; an optional first column of
// item names when its cells are not numbers). Errors name line and column.
#pragma once

#include <string>

#include "nodes/data/table.h"

namespace grounded::io {

// Throws std::invalid_argument("FILE:LINE:COL: ...") on malformed input:
// ragged rows, non-numeric cells, NaN/inf cells, an empty file, a header with no rows.
data::Table read_csv_table(const std::string& path, bool header);
data::Table parse_csv_table(const std::string& text, const std::string& name, bool header);

// Numbers written with 17 significant digits (round-trips exactly).
std::string format_csv_table(const data::Table& table);
std::string format_csv_labels(const data::Labels& labels);  // item,label
std::string format_csv_truth(const data::TruthLabels& truth);  // item,class (io.ReadTruth reads it)
void write_text_file(const std::string& path, const std::string& text);

}  // namespace grounded::io
