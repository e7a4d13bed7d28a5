#include "mocap/manifest_matrix_rows.hpp"

#include <map>
#include <optional>
#include <set>

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::mocap {

namespace {

bool has_folder(const std::string& path) { return path.find_first_of("/\\") != std::string::npos; }

bool is_window(const std::string& w) {
  if (w == "all") return true;
  const size_t dash = w.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == w.size()) return false;
  for (size_t i = 0; i < w.size(); ++i)
    if (i != dash && (w[i] < '0' || w[i] > '9')) return false;
  return true;
}

struct MatrixName {
  std::string file;                   ///< the file part
  std::optional<std::string> window;  ///< after the last ':', when it reads as a window
  bool denotes_path = false;
};

std::string row_window(const ManifestEntry& r) {
  return r.range.whole_file() ? std::string("all")
                              : std::to_string(r.range.start) + "-" + std::to_string(r.range.end);
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + quote(names[i], 200);
  return out;
}

}  // namespace

std::vector<size_t> match_matrix_rows(const std::vector<ManifestEntry>& rows,
                                      const std::vector<std::string>& matrix_names,
                                      const std::string& manifest_file, const std::string& matrix_file) {
  std::vector<MatrixName> parsed(matrix_names.size());
  std::set<std::string> qualified;  // file names the matrix names by a path somewhere
  for (size_t i = 0; i < matrix_names.size(); ++i) {
    MatrixName& m = parsed[i];
    m.file = matrix_names[i];
    const size_t colon = m.file.find_last_of(':');
    if (colon != std::string::npos && is_window(m.file.substr(colon + 1))) {
      m.window = m.file.substr(colon + 1);
      m.file.resize(colon);
    }
    if (has_folder(m.file)) qualified.insert(manifest_file_name(m.file));
  }
  for (MatrixName& m : parsed) m.denotes_path = has_folder(m.file) || qualified.count(m.file) > 0;

  std::vector<size_t> out;
  std::map<size_t, int> line_of;  // matrix index -> the manifest line that took it
  for (const ManifestEntry& r : rows) {
    const std::string path = manifest_path_name(r.amc), base = manifest_file_name(r.amc), window = row_window(r);
    std::vector<size_t> by_path, by_name;
    std::vector<std::string> same_file_name;  // for the message when nothing matches
    for (size_t i = 0; i < parsed.size(); ++i) {
      const MatrixName& m = parsed[i];
      if (manifest_file_name(m.file) == base) same_file_name.push_back(matrix_names[i]);
      if (m.window && *m.window != window) continue;
      if (m.file == path) by_path.push_back(i);
      else if (!m.denotes_path && m.file == base) by_name.push_back(i);
    }
    const std::vector<size_t>& found = by_path.empty() ? by_name : by_path;
    const std::string what = quote(r.amc, 200) + (r.range.whole_file() ? "" : " frames " + window);
    if (found.empty()) {
      std::string problem = escape(matrix_file, 200) + " has no motion named " + quote(r.name(), 200) + " for " + what;
      if (!same_file_name.empty())
        problem += "; its motions of that file name are " + quoted_list(same_file_name) +
                   ", which name other paths or windows";
      throw ParseError(manifest_file, r.line, "amc", problem,
                       "write the paths and windows the manifest of " + escape(matrix_file, 200) + " has");
    }
    if (found.size() > 1) {
      std::vector<std::string> names;
      for (size_t i : found) names.push_back(matrix_names[i]);
      throw ParseError(manifest_file, r.line, "amc",
                       what + " could be any of the motions " + quoted_list(names) + " of " + escape(matrix_file, 200),
                       "write the paths the manifest of " + escape(matrix_file, 200) + " has");
    }
    const auto [taken, first] = line_of.emplace(found[0], r.line);
    if (!first)
      throw ParseError(manifest_file, r.line, "amc",
                       what + " is the motion " + quote(matrix_names[found[0]], 200) + " of " + escape(matrix_file, 200) +
                           ", which line " + std::to_string(taken->second) + " already is",
                       "write the paths the manifest of " + escape(matrix_file, 200) + " has");
    out.push_back(found[0]);
  }
  return out;
}

}  // namespace lieshape::mocap
