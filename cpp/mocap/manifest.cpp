#include "mocap/manifest.hpp"

#include <climits>
#include <filesystem>
#include <map>
#include <vector>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "io/text_lines.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/text_tokens.hpp"

namespace lieshape::mocap {

std::string manifest_file_name(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string manifest_path_name(const std::string& path) {
  return std::filesystem::path(path).lexically_normal().generic_string();
}

std::string ManifestEntry::name() const { return window_name.empty() ? manifest_file_name(amc) : window_name; }

namespace {

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (true) {
    const size_t j = line.find('\t', i);
    std::string_view f = line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    fields.push_back(f);
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  return fields;
}

}  // namespace

std::vector<ManifestEntry> parse_manifest(std::string_view text, const std::string& file,
                                          size_t max_rows) {
  static const char* const kColumns[5] = {"label", "amc", "asf", "start", "end"};
  std::vector<ManifestEntry> rows;
  bool header = false;
  size_t columns = 5;  // 3: the header has no start and end (whole files)
  io::TextLines lines(text, file);
  io::TextLine tl;
  int line_no = 0;
  while (lines.next(tl)) {
    line_no = tl.number;
    const std::string_view line = tl.text;
    size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;
    const std::vector<std::string_view> f = split_tabs(line);
    if (!header) {
      bool ok = f.size() == 5 || f.size() == 3;
      for (size_t c = 0; ok && c < f.size(); ++c) ok = text::lower(f[c]) == kColumns[c];
      if (!ok)
        throw ParseError(file, line_no, "header", "got " + text::quote(line),
                         "expected the tab-separated header 'label amc asf start end', or 'label amc asf' for "
                         "whole files");
      columns = f.size();
      header = true;
      continue;
    }
    const std::string expected = columns == 5
                                     ? "expected 5: label, amc, asf, start, end; '-' in start and end for the whole file"
                                     : "expected 3: label, amc, asf (the header has no start and end)";
    if (f.size() < columns)  // (empty fields at the end of a line arrive here: trailing tabs are trimmed)
      throw ParseError(file, line_no, kColumns[f.size()],
                       "missing or empty (the row ends after " + std::to_string(f.size()) +
                           (f.size() == 1 ? " field)" : " tab-separated fields)"),
                       f.size() >= 3 ? "write '-' in start and end for the whole file" : expected);
    if (f.size() > columns)
      throw ParseError(file, line_no, "row", "has " + std::to_string(f.size()) + " tab-separated fields", expected);
    // What each field holds, for the message (it said "is empty ()" for the first three).
    static const char* const kExpected[] = {
        "the motion's class, e.g. Walk", "the motion file, .amc or .bvh, relative to the manifest",
        "the .asf skeleton of an AMC file, or '-' for a BVH file", "write '-' in start and end for the whole file",
        "write '-' in start and end for the whole file"};
    for (size_t c = 0; c < columns; ++c)
      if (f[c].empty()) throw ParseError(file, line_no, kColumns[c], "is empty", kExpected[c]);
    if (rows.size() >= max_rows)
      throw ParseError(file, line_no, "row", "more than " + std::to_string(max_rows) + " rows");
    ManifestEntry e;
    e.label = std::string(f[0]);
    e.amc = std::string(f[1]);
    e.asf = std::string(f[2]);
    e.line = line_no;
    if (is_bvh_path(e.amc) && e.asf != "-")
      throw ParseError(file, line_no, "asf",
                       "must be '-' for a BVH file (" + quote_path(e.amc) + " holds its own skeleton), got " +
                           text::quote(e.asf));
    if (e.asf.size() >= 4 && text::lower(e.asf.substr(e.asf.size() - 4)) == ".amc")
      throw ParseError(file, line_no, "asf",
                       text::quote(e.asf) + " is a motion (AMC); this column takes the skeleton, the .asf file");
    if (!is_bvh_path(e.amc) && e.asf == "-")
      throw ParseError(file, line_no, "asf",
                       "'-' is only for BVH files; the AMC file " + quote_path(e.amc) + " needs its ASF skeleton");
    const bool whole = columns == 3 || (f[3] == "-" && f[4] == "-");
    if (columns == 5 && !whole && (f[3] == "-" || f[4] == "-")) {
      const bool start_dash = f[3] == "-";
      throw ParseError(file, line_no, start_dash ? "start" : "end",
                       std::string("is '-' but ") + (start_dash ? "end" : "start") + " is " +
                           text::quote(start_dash ? f[4] : f[3]),
                       "'-' in both start and end means the whole file");
    }
    long long v[2] = {0, 0};
    for (int c = 0; c < 2 && !whole; ++c) {
      if (!text::parse_integer(f[3 + c], v[c]) || v[c] > INT_MAX)
        throw ParseError(file, line_no, kColumns[3 + c],
                         text::quote(f[3 + c]) + " is not an integer frame index");
    }
    if (!whole && v[0] < 0) throw ParseError(file, line_no, "start", "must be >= 0, got " + text::quote(f[3]));
    if (!whole && v[0] >= v[1])
      throw ParseError(file, line_no, "end",
                       "must be greater than start (" + std::to_string(v[0]) + "), got " +
                           text::quote(f[4]));
    e.range = {static_cast<int>(v[0]), static_cast<int>(v[1])};
    rows.push_back(std::move(e));
  }
  if (!header) throw ParseError(file, line_no, "header", "the manifest is empty (no header)");
  if (rows.empty()) throw ParseError(file, line_no, "row", "the manifest lists no motions");
  // Names (ManifestEntry::name): the file's name; files that share one (take.bvh in two folders)
  // are named by their paths as written; a file with several rows adds each row's window.
  std::map<std::string, std::vector<size_t>> by_name;
  for (size_t i = 0; i < rows.size(); ++i) by_name[manifest_file_name(rows[i].amc)].push_back(i);
  for (const auto& [base, group] : by_name) {
    std::map<std::string, std::vector<size_t>> by_file;  // rows of each file, in row order
    for (size_t i : group) by_file[manifest_path_name(rows[i].amc)].push_back(i);
    for (const auto& [path, same] : by_file) {
      const std::string stem = by_file.size() > 1 ? path : base;
      const auto window = [&](const ManifestEntry& r) {
        return stem + ":" +
               (r.range.whole_file() ? std::string("all") : std::to_string(r.range.start) + "-" + std::to_string(r.range.end));
      };
      std::map<std::string, int> windows;  // this file's window names -> the first row's line
      for (size_t i : same) {
        ManifestEntry& r = rows[i];
        r.window_name = same.size() > 1 ? window(r) : by_file.size() > 1 ? stem : std::string();
        const auto [seen, first] = windows.emplace(r.window_name, r.line);
        if (!first)
          throw ParseError(file, r.line, r.range.whole_file() ? "amc" : "start",
                           (r.range.whole_file() ? "the whole file " : "the same window of ") + quote_path(r.amc) +
                               " is already on line " + std::to_string(seen->second));
      }
    }
  }
  // The name heads a row and a column of the distance CSV (analysis/distance_csv.hpp): checked
  // here, before any pair is computed.
  for (const ManifestEntry& r : rows)
    if (r.name().find_first_of(",\"") != std::string::npos)
      throw ParseError(file, r.line, "amc",
                       "motion name '" + r.name() + "' has a comma or a quote, which the distance CSV cannot hold; rename the file");
  return rows;
}

}  // namespace lieshape::mocap
