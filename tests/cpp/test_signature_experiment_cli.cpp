// `lieshape experiment chapter4`: writes its tables for a small configuration and rejects bad
// options with a clear message.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli_runner.hpp"

namespace {

using lieshape::testutil::CliRun;
CliRun run(const std::string& args) { return lieshape::testutil::run_cli(args); }

#define REQUIRE_CLI() \
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH

}  // namespace

TEST(Chapter4Cli, WritesMatricesTruncationAndPerturbationTables) {
  REQUIRE_CLI();
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_ch4_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const CliRun r = run("experiment chapter4 --quiet --samples 25 --groups so3 se3 --levels 2 3 --max-sweep-level 3 --out " +
                       dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("(a) 12x12 d_sig* matrices"), std::string::npos) << r.out;
  for (const char* f : {"logsig_distance_summary.csv", "truncation.csv", "logsig_perturbation.csv",
                        "logsig_perturbation_fit.csv", "logsig_distances_so3_increments_L3.csv",
                        "logsig_distances_se3_thesis_L2_w2.csv", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("matrices").size(), (2u + 4u) * 2u);  // so3: 2 inputs, se3: 2 inputs x 2 weights; 2 levels
  std::ifstream m(dir / "logsig_distances_so3_increments_L3.csv");
  std::string header;
  std::getline(m, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 12) << header;
  std::filesystem::remove_all(dir);
}

TEST(Chapter4Cli, RejectsBadOptions) {
  REQUIRE_CLI();
  const std::string out = (lieshape::testutil::test_temp_dir("ch4") / "bad").string();
  for (const std::string& bad : {std::string("--groups so3x2"), std::string("--levels 0"), std::string("--inputs velocity"),
                                 std::string("--se3-weights -1"), std::string("--samples 1")}) {
    const CliRun r = run("experiment chapter4 --quiet --out " + out + " " + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.out.find("error"), std::string::npos) << bad << ": " << r.out;
  }
}
