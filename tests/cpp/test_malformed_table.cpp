// The malformed-input table (tests/malformed/table.json, written by tests/malformed/cases.py) run
// against the CLI: each case edits one clean file of tests/malformed/synthetic_clean/, runs `lieshape
// distances` (ASF, AMC, manifest cases) or `lieshape align` (curve cases) in a fresh folder, and
// checks either the error (non-zero exit and the message, which names file, line and field) or
// that the result equals the clean input's (numbers to the case's tolerance). The same table runs
// through the npm package in tests/js/malformed.test.ts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "file_text.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kTable = fs::path(LIESHAPE_SOURCE_DIR) / "tests/malformed";

using lieshape::testutil::slurp;  // the file's text, "" when it cannot be read

/// "\xHH" in table strings stands for the byte HH (JSON strings cannot hold non-UTF-8 bytes).
std::string decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 3 < s.size() + 0 && s[i + 1] == 'x') {
      out += static_cast<char>(std::stoi(s.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    lines.push_back(text.substr(pos, eol - pos));
    pos = eol + 1;
  }
  return lines;
}
std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  return f;
}
std::string join_fields(const std::vector<std::string>& f) {
  std::string out;
  for (size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
  return out;
}
std::string g17(double v, int digits = 17) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// Applies one edit of the table (the operations are listed in tests/malformed/README.md).
std::string apply(std::string text, const json& e) {
  const std::string op = e.at("op");
  const auto str = [&](const char* k) { return decode(e.at(k).get<std::string>()); };
  const auto num = [&](const char* k) { return e.at(k).get<int>(); };
  if (op == "prepend") return str("text") + text;
  if (op == "append") return text + str("text");
  if (op == "set") return str("text");
  if (op == "strip-final-newline") {
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  }
  if (op == "eol") {
    std::string out;
    for (char c : text) out += c == '\n' ? str("text") : std::string(1, c);
    return out;
  }
  if (op == "utf16le") {
    std::string out = "\xFF\xFE";
    for (char c : text) out += std::string(1, c) + '\0';
    return out;
  }
  if (op == "replace") {
    const std::string from = str("from"), to = str("to");
    const bool all = e.value("all", false);
    size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("table: replace did not find its text");
    while (at != std::string::npos) {
      text.replace(at, from.size(), to);
      if (!all) break;
      at = text.find(from, at + to.size());
    }
    return text;
  }
  std::vector<std::string> lines = split_lines(text);
  const auto at_line = [&](int line) -> std::string& {
    if (line < 1 || line > static_cast<int>(lines.size())) throw std::runtime_error("table: no such line");
    return lines[static_cast<size_t>(line - 1)];
  };
  if (op == "suffix-lines") {
    for (auto& l : lines) l += str("text");
  } else if (op == "suffix-line") {
    at_line(num("line")) += str("text");
  } else if (op == "insert-at-line") {
    at_line(num("line")).insert(static_cast<size_t>(num("column") - 1), str("text"));
  } else if (op == "line") {
    at_line(num("line")) = str("text");
  } else if (op == "truncate-lines") {
    size_t keep = lines.size();
    if (e.contains("keep")) keep = static_cast<size_t>(std::floor(lines.size() * e.at("keep").get<double>()));
    if (e.contains("drop-last")) keep = lines.size() - static_cast<size_t>(num("drop-last"));
    if (e.contains("keep-lines")) keep = static_cast<size_t>(num("keep-lines"));
    lines.resize(keep);
  } else if (op == "round" || op == "map-s" || op == "drop-last-field-all") {
    for (auto& l : lines) {
      if (l.empty() || l[0] == '#') continue;
      std::vector<std::string> f = split_fields(l);
      if (op == "round")
        for (size_t i = 1; i < f.size(); ++i) f[i] = g17(std::stod(f[i]), num("digits"));
      if (op == "map-s") f[0] = g17(std::stod(f[0]) * e.at("scale").get<double>() + e.at("shift").get<double>());
      if (op == "drop-last-field-all") f.pop_back();
      l = join_fields(f);
    }
  } else if (op == "map-s-line" || op == "field" || op == "drop-last-field" || op == "negate-row-rotation") {
    std::string& l = at_line(num("line"));
    std::vector<std::string> f = split_fields(l);
    if (op == "map-s-line") f[0] = str("value");
    if (op == "field") f[static_cast<size_t>(num("field") - 1)] = str("text");
    if (op == "drop-last-field") f.pop_back();
    if (op == "negate-row-rotation")
      for (size_t i = 1; i <= 9; ++i) f[i] = g17(-std::stod(f[i]));
    l = join_fields(f);
  } else if (op != "group") {
    throw std::runtime_error("table: unknown edit '" + op + "'");
  }
  return join_lines(lines);
}

struct CaseRun {
  lieshape::testutil::CliRun cli;
  fs::path dir;
};

/// Writes the clean files (with `file` replaced by `edited`) to a fresh folder and runs the CLI.
CaseRun run_case(const std::string& id, const std::string& format, const std::string& file, const std::string* edited,
             const std::string& group) {
  const fs::path dir = fs::temp_directory_path() / ("lieshape_malformed_" + std::to_string(::getpid())) / id;
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  for (const auto& entry : fs::directory_iterator(kTable / "synthetic_clean")) {
    const std::string name = entry.path().filename().string();
    std::ofstream(dir / name, std::ios::binary) << (edited && name == file ? *edited : slurp(entry.path()));
  }
  std::string args;
  if (format == "curve")
    args = "align " + (dir / "a.csv").string() + " " + (dir / "b.csv").string() + " --format json --group " + group;
  else
    args = "distances --manifest " + (dir / "motions.tsv").string() + " --method dp --preset default --quiet --out -";
  return {lieshape::testutil::run_cli(args), dir};
}

/// Tokens of a result: numbers compared to `tol` (relative to max(1, |x|)), other text exactly.
::testing::AssertionResult same_result(const std::string& a, const std::string& b, double tol) {
  const auto tokens = [](const std::string& s) {
    std::vector<std::string> t;
    std::string cur;
    for (char c : s) {
      if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' || c == '[' || c == ']' || c == '{' || c == '}') {
        if (!cur.empty()) t.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) t.push_back(cur);
    return t;
  };
  const auto ta = tokens(a), tb = tokens(b);
  if (ta.size() != tb.size()) return ::testing::AssertionFailure() << "different shape:\n" << a << "\nvs\n" << b;
  for (size_t i = 0; i < ta.size(); ++i) {
    char* end = nullptr;
    const double x = std::strtod(ta[i].c_str(), &end);
    const bool number = end && *end == '\0';
    if (number) {
      const double y = std::strtod(tb[i].c_str(), nullptr);
      if (!(std::abs(x - y) <= tol * std::max(1.0, std::abs(x))))
        return ::testing::AssertionFailure() << "number " << ta[i] << " vs " << tb[i];
    } else if (ta[i] != tb[i]) {
      return ::testing::AssertionFailure() << "'" << ta[i] << "' vs '" << tb[i] << "'";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(MalformedTable, HasAtLeast100CasesAcrossAllFormats) {
  const json table = json::parse(slurp(kTable / "table.json"));
  std::map<std::string, int> per_format;
  for (const auto& c : table.at("cases")) ++per_format[c.at("format").get<std::string>()];
  EXPECT_GE(table.at("cases").size(), 100u);
  for (const char* f : {"asf", "amc", "manifest", "curve"}) EXPECT_GE(per_format[f], 20) << f;
}

TEST(MalformedTable, EveryCaseThroughTheCli) {
  const json table = json::parse(slurp(kTable / "table.json"));
  const CaseRun clean_mocap = run_case("clean_mocap", "asf", "", nullptr, "so3");
  const CaseRun clean_curve = run_case("clean_curve", "curve", "", nullptr, "so3");
  ASSERT_EQ(clean_mocap.cli.status, 0) << clean_mocap.cli.out;
  ASSERT_EQ(clean_curve.cli.status, 0) << clean_curve.cli.out;
  int checked = 0;
  for (const auto& c : table.at("cases")) {
    const std::string id = c.at("id"), format = c.at("format"), expect = c.at("expect");
    const std::string file = table.at("files").at(format);
    SCOPED_TRACE("case " + id);
    std::string text = slurp(kTable / "synthetic_clean" / file);
    std::string group = "so3";
    for (const auto& e : c.at("edits")) {
      text = apply(text, e);
      if (e.at("op") == "group") group = e.at("group");
    }
    const CaseRun r = run_case(id, format, file, &text, group);
    if (expect == "fail") {
      EXPECT_NE(r.cli.status, 0) << r.cli.out;
      EXPECT_NE(r.cli.out.find(c.at("message").get<std::string>()), std::string::npos)
          << "wanted: " << c.at("message").get<std::string>() << "\ngot: " << r.cli.out;
      if (c.contains("cliMessage"))
        EXPECT_NE(r.cli.out.find(c.at("cliMessage").get<std::string>()), std::string::npos) << r.cli.out;
      EXPECT_EQ(r.cli.out.find("lieshape: error: "), 0u) << r.cli.out;  // one clean line, no crash
    } else {
      EXPECT_EQ(r.cli.status, 0) << r.cli.out;
      if (expect == "accept")
        EXPECT_TRUE(same_result(r.cli.out, (format == "curve" ? clean_curve : clean_mocap).cli.out,
                                c.value("tolerance", 1e-12)));
    }
    fs::remove_all(r.dir);
    ++checked;
  }
  fs::remove_all(clean_mocap.dir.parent_path());
  EXPECT_GE(checked, 100);
}
