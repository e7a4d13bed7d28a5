#include "io/csv_reader.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "io/decimal.hpp"
#include "io/text_lines.hpp"

namespace lieshape::io {

namespace {
bool is_separator(char c) { return c == ',' || c == '\t' || c == ';' || c == ' '; }

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  const bool has_delimiter = line.find_first_of(",;\t") != std::string_view::npos;
  size_t i = 0;
  while (i <= line.size()) {
    if (!has_delimiter) {  // whitespace-separated: collapse runs of spaces
      while (i < line.size() && line[i] == ' ') ++i;
      if (i == line.size()) break;
    }
    size_t j = i;
    while (j < line.size() && (has_delimiter ? (line[j] != ',' && line[j] != ';' && line[j] != '\t') : line[j] != ' ')) ++j;
    std::string_view field = line.substr(i, j - i);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    fields.push_back(field);
    if (j >= line.size()) break;
    i = j + 1;
  }
  return fields;
}

/// A header field is a name: it starts with a letter, '_' or a quote and is not "nan"/"inf".
bool is_name(std::string_view field) {
  if (field.empty() || is_non_finite_word(field)) return false;
  const char c = field.front();
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == '"' || c == '\'' ||
         static_cast<unsigned char>(c) >= 0x80;
}
}  // namespace

NumericTable read_numeric_csv(std::string_view text, const std::string& file, size_t max_values) {
  std::vector<double> values;
  std::vector<int> lines;
  size_t columns = 0;
  bool seen_content = false;
  TextLines reader(text, file);
  TextLine tl;
  while (reader.next(tl)) {
    const int line_no = tl.number;
    const std::string_view line = tl.text;
    size_t first = 0;
    while (first < line.size() && is_separator(line[first])) ++first;
    if (first == line.size() || line[first] == '#') continue;
    const std::vector<std::string_view> fields = split_fields(line);
    if (!seen_content) {
      seen_content = true;
      // A header is a first line of names only. A first line that mixes names and numbers is a
      // data row with a mistake (e.g. "0..0,1,2"), reported below rather than dropped.
      bool names_only = true;
      for (std::string_view f : fields) names_only = names_only && is_name(f);
      if (names_only) continue;
    }
    if (columns == 0) columns = fields.size();
    if (fields.size() != columns)
      throw ParseError(file, line_no, "row", "has " + std::to_string(fields.size()) + " fields",
                       "expected " + std::to_string(columns) + " like the first data row");
    if (values.size() + fields.size() > max_values)
      throw ParseError(file, line_no, "row", "more than " + std::to_string(max_values) + " values",
                       "the limit of one table");
    for (size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      const DecimalStatus status = parse_decimal(fields[c], v);
      if (status == DecimalStatus::NotANumber && !is_non_finite_word(fields[c]))
        throw ParseError(file, line_no, "column " + std::to_string(c + 1),
                         quote(fields[c]) + " is not a number", "expected a decimal number such as -1.25e-3");
      if (status != DecimalStatus::Ok)
        throw ParseError(file, line_no, "column " + std::to_string(c + 1),
                         quote(fields[c]) + " is not finite", "expected a finite number");
      values.push_back(v);
    }
    lines.push_back(line_no);
  }
  NumericTable table;
  table.source_lines = std::move(lines);
  const Eigen::Index rows = static_cast<Eigen::Index>(table.source_lines.size());
  table.values = rows == 0 ? RowMatrix(0, 0)
                           : RowMatrix(Eigen::Map<RowMatrix>(values.data(), rows, static_cast<Eigen::Index>(columns)));
  return table;
}

}  // namespace lieshape::io
