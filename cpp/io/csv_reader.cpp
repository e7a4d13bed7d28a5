#include "io/csv_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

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

bool parse_double(std::string_view field, double& out) {
  if (field.empty() || field.size() > 64) return false;
  char buf[72];
  field.copy(buf, field.size());
  buf[field.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  out = std::strtod(buf, &end);
  return end == buf + field.size() && errno != ERANGE;
}
}  // namespace

NumericTable read_numeric_csv(std::string_view text, const std::string& file, size_t max_values) {
  std::vector<double> values;
  std::vector<int> lines;
  size_t columns = 0;
  int line_no = 0;
  bool seen_content = false;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    size_t first = 0;
    while (first < line.size() && (is_separator(line[first]) || line[first] == '\t')) ++first;
    if (first == line.size() || line[first] == '#') continue;
    const std::vector<std::string_view> fields = split_fields(line);
    double probe;
    if (!seen_content && !parse_double(fields.front(), probe)) {
      seen_content = true;  // header line
      continue;
    }
    seen_content = true;
    if (columns == 0) columns = fields.size();
    if (fields.size() != columns)
      throw ParseError(file, line_no, "row", "has " + std::to_string(fields.size()) +
                                                 " fields, expected " + std::to_string(columns));
    for (size_t c = 0; c < fields.size(); ++c) {
      double v;
      if (!parse_double(fields[c], v))
        throw ParseError(file, line_no, "column " + std::to_string(c + 1),
                         "'" + std::string(fields[c].substr(0, 40)) + "' is not a number");
      if (!std::isfinite(v))
        throw ParseError(file, line_no, "column " + std::to_string(c + 1), "value is not finite");
      values.push_back(v);
    }
    if (values.size() > max_values)
      throw ParseError(file, line_no, "", "more than " + std::to_string(max_values) + " values");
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
