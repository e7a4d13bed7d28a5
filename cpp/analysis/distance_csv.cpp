#include "analysis/distance_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"
#include "io/decimal.hpp"
#include "io/text_lines.hpp"

namespace lieshape::analysis {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

std::string column_field(const std::vector<std::string>& names, size_t col) {
  return "column " + std::to_string(col + 2) + " (" + names[col] + ")";
}

}  // namespace

NamedDistanceMatrix parse_distance_csv(std::string_view text, const std::string& file,
                                       double symmetry_tolerance) {
  NamedDistanceMatrix m;
  std::vector<int> line_of_row;
  bool have_header = false;
  size_t n = 0, row = 0;
  int line_no = 0;
  // io::TextLines: a BOM (as spreadsheets save a CSV), CR/CRLF line ends, NUL and non-UTF-8 bytes
  // are read as in every other format.
  io::TextLines lines(text, file);
  io::TextLine tl;
  while (lines.next(tl)) {
    const std::string_view line = tl.text;
    line_no = tl.number;
    if (trim(line).empty()) continue;
    const auto fields = split_fields(line);
    if (!have_header) {
      if (fields[0] != "motion")
        throw ParseError(file, line_no, "column 1", "header must start with 'motion', found '" +
                                                        std::string(fields[0]) + "'");
      if (fields.size() < 2) throw ParseError(file, line_no, "", "header names no motions");
      std::unordered_map<std::string, size_t> seen;
      for (size_t c = 1; c < fields.size(); ++c) {
        const std::string name(fields[c]);
        if (name.empty()) throw ParseError(file, line_no, "column " + std::to_string(c + 1), "empty motion name");
        if (!seen.emplace(name, c).second)
          throw ParseError(file, line_no, "column " + std::to_string(c + 1),
                           "motion name '" + name + "' repeats column " + std::to_string(seen[name] + 1));
        m.names.push_back(name);
      }
      n = m.names.size();
      m.values.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
      have_header = true;
      continue;
    }
    if (row >= n) throw ParseError(file, line_no, "", "more rows than the " + std::to_string(n) + " header names");
    if (fields.size() != n + 1)
      throw ParseError(file, line_no, "", "row has " + std::to_string(fields.size()) + " fields, expected " +
                                              std::to_string(n + 1));
    if (fields[0] != m.names[row])
      throw ParseError(file, line_no, "column 1", "row name '" + std::string(fields[0]) + "' should be '" +
                                                      m.names[row] + "' (rows must follow the header order)");
    for (size_t c = 0; c < n; ++c) {
      const std::string field(fields[c + 1]);
      double v = 0.0;
      const io::DecimalStatus status = io::parse_decimal(field, v);
      if (status == io::DecimalStatus::NotANumber && !io::is_non_finite_word(field))
        throw ParseError(file, line_no, column_field(m.names, c), "'" + field + "' is not a number");
      if (status != io::DecimalStatus::Ok) throw ParseError(file, line_no, column_field(m.names, c), "'" + field + "' is not finite");
      if (v < 0.0) throw ParseError(file, line_no, column_field(m.names, c), "negative distance " + field);
      if (c == row && v != 0.0)
        throw ParseError(file, line_no, column_field(m.names, c), "diagonal entry is " + field + ", not 0");
      m.values(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(c)) = v;
    }
    line_of_row.push_back(line_no);
    ++row;
  }
  if (!have_header) throw ParseError(file, 0, "", "empty distance matrix file (no header)");
  if (row < n)
    throw ParseError(file, line_no, "", "only " + std::to_string(row) + " rows for " + std::to_string(n) +
                                            " motions (truncated file?)");
  const double largest = n > 0 ? m.values.cwiseAbs().maxCoeff() : 0.0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double a = m.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      const double b = m.values(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
      if (!symmetric_entries(a, b, largest, symmetry_tolerance)) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "%.17g vs %.17g", a, b);
        throw ParseError(file, line_of_row[j], column_field(m.names, i),
                         "matrix is not symmetric: (" + m.names[i] + ", " + m.names[j] + ") vs (" +
                             m.names[j] + ", " + m.names[i] + "): " + buf);
      }
    }
  return m;
}

std::string write_distance_csv(const NamedDistanceMatrix& m) {
  const auto n = static_cast<Eigen::Index>(m.names.size());
  if (m.values.rows() != n || m.values.cols() != n)
    throw DimensionMismatch("distance CSV: " + std::to_string(n) + " names for a " +
                            std::to_string(m.values.rows()) + " x " + std::to_string(m.values.cols()) + " matrix");
  std::string out = "motion";
  for (const auto& name : m.names) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
      throw InvalidArgument("distance CSV: motion name '" + name + "' is empty or has a comma, quote or line break");
    out += "," + name;
  }
  out += "\n";
  char buf[32];
  for (Eigen::Index i = 0; i < n; ++i) {
    out += m.names[static_cast<size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j) {
      std::snprintf(buf, sizeof buf, ",%.17g", m.values(i, j));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

NamedDistanceMatrix restrict_distance_matrix(const NamedDistanceMatrix& m,
                                             const std::vector<std::string>& names) {
  std::unordered_map<std::string, Eigen::Index> index;
  for (size_t i = 0; i < m.names.size(); ++i) index.emplace(m.names[i], static_cast<Eigen::Index>(i));
  std::vector<Eigen::Index> pick;
  std::unordered_map<std::string, bool> used;
  for (const auto& name : names) {
    const auto it = index.find(name);
    if (it == index.end()) throw InvalidArgument("distance matrix has no motion named '" + name + "'");
    if (used[name]) throw InvalidArgument("motion '" + name + "' requested twice");
    used[name] = true;
    pick.push_back(it->second);
  }
  NamedDistanceMatrix out;
  out.names = names;
  const auto k = static_cast<Eigen::Index>(pick.size());
  out.values.resize(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) out.values(a, b) = m.values(pick[static_cast<size_t>(a)], pick[static_cast<size_t>(b)]);
  return out;
}

}  // namespace lieshape::analysis
