#pragma once
/// \file csv_reader.hpp
/// A small, strict reader for numeric CSV text (comma, tab, semicolon or space separated).
/// Lines come from io::TextLines (BOM, line endings, NUL, non-UTF-8, trailing whitespace). Lines
/// that are blank or start with '#' are skipped. The first other line is a header, and skipped,
/// only when every field is a name (starts with a letter, '_' or a quote; "nan"/"inf" are not
/// names); a first line that mixes names and numbers is a data row and its bad field an error, so
/// no row is ever dropped silently. Every row must have the same number of fields, every field
/// must be a finite number (io/decimal.hpp); violations throw ParseError naming the file, the
/// 1-based line and the 1-based column.
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace lieshape::io {

struct NumericTable {
  RowMatrix values;
  std::vector<int> source_lines;  // 1-based line of each row, for later error messages
};

/// Parses `text`; `file` names the source in errors. Throws ParseError on malformed input and
/// when there are more than `max_values` numbers in total (a guard against absurd inputs).
NumericTable read_numeric_csv(std::string_view text, const std::string& file,
                              size_t max_values = size_t(1) << 28);

}  // namespace lieshape::io
