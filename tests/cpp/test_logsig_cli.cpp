// `lieshape logsig` / `lieshape sig`: values equal the library's, one per line with %.17g, and
// malformed CSV or absurd levels give a clear error (exit status 1, message naming the problem).
#include <gtest/gtest.h>

#include <cmath>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli_runner.hpp"
#include "signature/log_signature.hpp"
#include "signature/lyndon_basis.hpp"
#include "signature/path_signature.hpp"

using namespace lieshape;

namespace {

using testutil::CliRun;
CliRun run(const std::string& args) { return testutil::run_cli(args); }

std::string temp_file(const std::string& name, const std::string& contents) {
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_test_logsig_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << contents;
  return path;
}

std::vector<double> parse_lines(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) v.push_back(std::stod(line));
  return v;
}

const char* kPath = "x,y,z\n0.1,0.2,0.3\n1.0,-0.5,0.25\n0.75,0.5,1.5\n-0.2,0.1,0.9\n";

RowMatrix path_matrix() {
  RowMatrix p(4, 3);
  p << 0.1, 0.2, 0.3, 1.0, -0.5, 0.25, 0.75, 0.5, 1.5, -0.2, 0.1, 0.9;
  return p;
}

#define REQUIRE_CLI() \
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH

}  // namespace

TEST(LogsigCli, PrintsTheLibraryValuesOnePerLine) {
  REQUIRE_CLI();
  const std::string file = temp_file("path.csv", kPath);
  const CliRun ls = run("logsig --level 4 --in " + file);
  ASSERT_EQ(ls.status, 0) << ls.out;
  const VectorXd expected = signature::log_signature(path_matrix(), 4);
  const std::vector<double> got = parse_lines(ls.out);
  ASSERT_EQ(got.size(), static_cast<size_t>(expected.size()));
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[static_cast<Eigen::Index>(i)]) << i;  // %.17g round-trips

  const CliRun s = run("sig --level 3 --in " + file);
  ASSERT_EQ(s.status, 0) << s.out;
  const VectorXd sig = signature::path_signature(path_matrix(), 3).without_unit();
  const std::vector<double> got_sig = parse_lines(s.out);
  ASSERT_EQ(got_sig.size(), 39u);
  for (size_t i = 0; i < got_sig.size(); ++i) EXPECT_EQ(got_sig[i], sig[static_cast<Eigen::Index>(i)]) << i;

  const CliRun labelled = run("logsig --level 2 --labels --in " + file);
  ASSERT_EQ(labelled.status, 0) << labelled.out;
  EXPECT_NE(labelled.out.find("[1,3]\t"), std::string::npos) << labelled.out;
  // From 10 letters on, iisignature writes '?'; the labels number them instead, so each is unique.
  std::string wide;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 11; ++c) wide += std::to_string(std::sin(1.0 + r * 11 + c)) + (c < 10 ? "," : "\n");
  const CliRun eleven = run("logsig --level 2 --labels --in " + temp_file("wide.csv", wide));
  ASSERT_EQ(eleven.status, 0) << eleven.out;
  EXPECT_NE(eleven.out.find("\n[1,10]\t"), std::string::npos) << eleven.out;
  EXPECT_NE(eleven.out.find("\n11\t"), std::string::npos) << eleven.out;
  EXPECT_EQ(eleven.out.find('?'), std::string::npos) << eleven.out;
}

TEST(LogsigCli, MalformedInputAndAbsurdLevelsAreClearErrors) {
  REQUIRE_CLI();
  const CliRun ragged = run("logsig --level 2 --in " + temp_file("ragged.csv", "1,2,3\n4,5\n"));
  EXPECT_NE(ragged.status, 0);
  EXPECT_NE(ragged.out.find("ragged.csv:2"), std::string::npos) << ragged.out;
  EXPECT_NE(ragged.out.find("expected 3"), std::string::npos) << ragged.out;

  const CliRun word = run("sig --level 2 --in " + temp_file("word.csv", "1,2\n3,abc\n"));
  EXPECT_NE(word.status, 0);
  EXPECT_NE(word.out.find("word.csv:2: column 2"), std::string::npos) << word.out;

  const std::string good = temp_file("good.csv", kPath);
  const CliRun zero = run("logsig --level 0 --in " + good);
  EXPECT_NE(zero.status, 0);
  EXPECT_NE(zero.out.find("--level: must be >= 1, got 0"), std::string::npos) << zero.out;

  const CliRun huge = run("logsig --level 60 --in " + good);
  EXPECT_NE(huge.status, 0);
  EXPECT_NE(huge.out.find("limit"), std::string::npos) << huge.out;
  EXPECT_EQ(huge.out.find("bad_alloc"), std::string::npos) << huge.out;

  // Finite points whose signature or log-signature overflows: an error, not inf or NaN values.
  const std::string far = temp_file("far.csv", "1e200,0\n-1e200,1\n");
  for (const char* cmd : {"sig", "logsig"}) {
    const CliRun r = run(std::string(cmd) + " --level 3 --in " + far);
    EXPECT_EQ(r.status, 1 << 8) << r.out;
    EXPECT_EQ(r.out, "lieshape: error: the signature at level 3 overflows a double: the path moves too far (an "
                     "increment of 2e200 in one coordinate); rescale the path\n");
  }
  const std::string edge = temp_file("edge.csv", "0,0\n1e103,1e103\n");  // S_3 = 1.67e308, its log's terms overflow
  EXPECT_EQ(run("sig --level 3 --in " + edge).status, 0);
  const CliRun log = run("logsig --level 3 --in " + edge);
  EXPECT_EQ(log.status, 1 << 8) << log.out;
  EXPECT_NE(log.out.find("the log-signature at level 3 overflows a double"), std::string::npos) << log.out;

  // A file without points is named (it said "path has no points (0 rows, 0 columns)").
  for (const char* cmd : {"logsig", "sig"}) {
    const std::string file = temp_file("empty.csv", "# nothing\n");
    const CliRun empty = run(std::string(cmd) + " --level 2 --in " + file);
    EXPECT_EQ(empty.status, 1 << 8) << empty.out;
    EXPECT_EQ(empty.out.rfind("lieshape: error: " + file + ": rows: the file has no points", 0), 0u) << empty.out;
  }

  const CliRun missing = run("sig --level 2 --in /nonexistent/path.csv");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.out.find("/nonexistent/path.csv"), std::string::npos) << missing.out;
}
