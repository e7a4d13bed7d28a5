// `lieshape experiment chapter3`: writes its tables for a small configuration, prints the summary
// and rejects bad options with a clear message.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "cli_runner.hpp"

namespace {

using lieshape::testutil::CliRun;
CliRun run(const std::string& args) { return lieshape::testutil::run_cli(args); }

#define REQUIRE_CLI() \
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH

TEST(Chapter3Cli, WritesAllTables) {
  REQUIRE_CLI();
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_ch3_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  const CliRun r = run("experiment chapter3 --quiet --samples 30 --groups so3,se3 --max-depth 3 --depth 3 "
                       "--lm-pieces 6 --lm-restarts 2 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"(a) phi recovery", "(b) 12x12 distance matrices", "(c) depth sweep", "(d) perturbation"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  for (const char* f : {"drift.csv", "warps.csv", "recovery.csv", "distance_summary.csv", "distances_so3_dp.csv",
                        "distances_so3_lm.csv", "distances_se3_dp.csv", "distances_se3_dp_w4.csv", "distances_se3_lm.csv",
                        "depth_sweep.csv", "perturbation.csv", "perturbation_fit.csv", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("samples"), 30);
  EXPECT_EQ(j.at("distance_ratio").size(), 5u);  // so3: dp, lm; se3: dp, dp w=4, lm
  EXPECT_EQ(j.at("warps").size(), 3u);
  // recovery.csv: header + 9 pairs x (so3: dp, lm; se3: dp, dp w=4, lm)
  std::ifstream rec(dir / "recovery.csv");
  int lines = 0;
  for (std::string line; std::getline(rec, line);) ++lines;
  EXPECT_EQ(lines, 1 + 9 * 5);
  std::filesystem::remove_all(dir);
}

TEST(Chapter3Cli, RejectsBadOptions) {
  REQUIRE_CLI();
  const std::string out = (lieshape::testutil::test_temp_dir("ch3") / "bad").string();
  for (const std::string& bad :
       {std::string("--groups so3x2"), std::string("--groups so4"), std::string("--samples 1"), std::string("--samples 0"),
        std::string("--max-depth 0"), std::string("--lm-pieces 0"), std::string("--lm-restarts 0"),
        std::string("--warp-seeds -1,2,3"), std::string("--lm-seed -4"), std::string("--lm-matrices some"),
        std::string("--depth 0"), std::string("--rotation-weight nan")}) {
    const CliRun r = run("experiment chapter3 --quiet --out " + out + " " + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.out.find("rror"), std::string::npos) << bad << ": " << r.out;
  }
  std::filesystem::remove_all(out);
}

}  // namespace
