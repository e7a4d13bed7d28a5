// The lieshape CLI end to end: `align` on curve files, `demo`, and error reporting.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_runner.hpp"
#include "align/dp_alignment.hpp"
#include "io/curve_csv.hpp"
#include "study/motion_study.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {
using testutil::CliRun;
CliRun run(const std::string& args) { return testutil::run_cli(args); }

std::string temp_file(const std::string& name, const std::string& contents) {
  const auto dir = testutil::test_temp_dir("test_cli");
  const auto path = (dir / name).string();
  std::ofstream(path) << contents;
  return path;
}
}  // namespace

TEST(Cli, AlignPrintsTheLibraryResult) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  std::mt19937_64 rng(71);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const curve::DiscreteCurve c1 = testutil::random_curve(rng, g, 30), c2 = testutil::random_curve(rng, g, 25);
  const std::string a = temp_file("a.csv", io::write_curve_csv(c1)), b = temp_file("b.csv", io::write_curve_csv(c2));
  // No --preset: the default preset's DP options, with the flags given overriding them.
  const CliRun r = run("align " + a + " " + b + " --depth 5 --energy squared");
  ASSERT_EQ(r.status, 0) << r.out;
  align::AlignmentOptions opt = study::preset("default", study::Method::Dp).dp;
  opt.dp.depth = 5;
  opt.dp.energy = align::DpEnergy::SquaredL2;
  const align::Alignment expected = align::align_dp(io::read_curve_csv(io::write_curve_csv(c1), "a", g.kind),
                                                    io::read_curve_csv(io::write_curve_csv(c2), "b", g.kind), opt);
  double distance = -1;
  ASSERT_EQ(std::sscanf(r.out.c_str(), "distance %lf", &distance), 1) << r.out;
  EXPECT_DOUBLE_EQ(distance, expected.distance);
  EXPECT_NE(r.out.find("phi\n"), std::string::npos);
  const CliRun j = run("align " + a + " " + b + " --depth 5 --format json");
  ASSERT_EQ(j.status, 0) << j.out;
  EXPECT_NE(j.out.find("\"phi\""), std::string::npos);
}

TEST(Cli, ErrorsAreClearAndNonZero) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const std::string good = temp_file("good.csv", "0,1,0,0,0,1,0,0,0,1\n1,1,0,0,0,1,0,0,0,1\n");
  const std::string bad = temp_file("bad.csv", "0,1,0,0,0,1,0,0,0,1\n1,1,0,0,0,1,zz,0,0,1\n");
  CliRun r = run("align " + good + " " + bad);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("bad.csv:2: column 7: 'zz' is not a number"), std::string::npos) << r.out;
  // An empty file name is named as such, not as a file ": cannot open the file".
  for (const std::string& args : {"align " + good + " ''", std::string("joints ''"), std::string("logsig --in ''")}) {
    r = run(args);
    EXPECT_EQ(r.status, 1 << 8) << args;
    EXPECT_EQ(r.out, "lieshape: error: an input file name is empty (an unset shell variable?)\n") << args;
  }
  r = run("align " + good + " /nonexistent/x.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("/nonexistent/x.csv: cannot open the file (it does not exist)"), std::string::npos) << r.out;
  r = run("align " + good + " " + good + " --depth 0");
  EXPECT_EQ(r.status, 2 << 8);
  EXPECT_NE(r.out.find("lieshape: error: --depth: must be >= 1, got 0"), std::string::npos) << r.out;
  // A depth whose step tables alone exceed the memory limit is refused with the options, by name.
  r = run("align " + good + " " + good + " --depth 400");
  EXPECT_EQ(r.status, 2 << 8);
  EXPECT_NE(r.out.find("lieshape: error: --depth 400 needs "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("above the limit of 512.0 MiB"), std::string::npos) << r.out;
  // Option values the core refuses are named by their flags, not the core's field names, and are
  // option errors (exit status 2, as --threads -1), found before any file is read.
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--rotation-weight -1", "lieshape: error: --rotation-weight: must be from 1e-6 to 1e6, got -1"},
           {"--rotation-weight 1e308", "lieshape: error: --rotation-weight: must be from 1e-6 to 1e6, got 1e308"},
           {"--samples-per-second 0", "lieshape: error: --samples-per-second: must be from 1/60"},
           {"--max-samples 1", "lieshape: error: --max-samples: must be in [2, 100000], got 1"},
           {"--max-samples 99999999999", "lieshape: error: --max-samples: must be <= 2147483647, got 99999999999"},
           {"--lambda nan", "lieshape: error: --lambda: must be finite and >= 0, got NaN"},
           {"--lambda -1", "lieshape: error: --lambda: must be finite and >= 0, got -1"},
           {"--depth ''", "lieshape: error: --depth: '' is not a whole number"},
           {"--max-table-mib 0", "lieshape: error: --max-table-mib: must be a number of MiB from 1/1024 (1 KiB) up, got 0 "},
           {"--max-table-mib 1e-9", "lieshape: error: --max-table-mib: must be a number of MiB from 1/1024 (1 KiB) up, got 1e-9 "},
           {"--max-table-mib 1e999", "lieshape: error: --max-table-mib: must be a number of MiB from 1/1024 (1 KiB) up, got 1e999 "},
           {"--distance objective --lambda 1",
            "lieshape: error: --distance objective (the square root of the DP objective) needs --energy squared and "
            "--lambda 0"},
           {"--energy fast", "lieshape: error: unknown --energy 'fast' (squared or sum-of-norms)"},
           {"--format yaml", "lieshape: error: --format: must be one of text, json; got 'yaml'"},
           {"--group so4", "lieshape: error: --group: unknown group 'so4'"},
           {"--preset fancy", "lieshape: error: --preset: unknown preset 'fancy'"}}) {
    r = run("align /nonexistent/a.csv /nonexistent/b.csv " + args);
    EXPECT_EQ(r.status, 2 << 8) << args << "\n" << r.out;
    EXPECT_EQ(r.out.rfind(message, 0), 0u) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("(lieshape align --help lists the options)"), std::string::npos) << r.out;
  }
  // A mistyped command is named, with the list of commands.
  r = run("distance --manifest m.tsv");
  EXPECT_EQ(r.status, 2 << 8);
  EXPECT_NE(r.out.find("unknown command 'distance' (commands: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("distances, "), std::string::npos) << r.out;
  // Option mistakes the parser finds read like the CLI's other errors, with exit status 2.
  for (const std::string& args : {"align " + good + " " + good + " --bogus", "align " + good,
                                  "align " + good + " " + good + " --depth ten"}) {
    r = run(args);
    EXPECT_EQ(r.status, 2 << 8) << args << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("lieshape: error: ", 0), 0u) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("(lieshape align --help lists the options)"), std::string::npos) << r.out;
  }
  // Whole-number flags with a lower bound say so in the parser's words (exit 2).
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"logsig --level 0 --in " + good, "lieshape: error: --level: must be >= 1, got 0 (lieshape logsig --help"},
           {"logsig --level 2.5 --in " + good, "lieshape: error: --level: '2.5' is not a whole number"},
           {"distances --manifest m.tsv --out d.csv --threads -1", "lieshape: error: --threads: must be >= 0, got -1"},
           {"search --manifest m.tsv --query 0 --out r.tsv --threads -3", "lieshape: error: --threads: must be >= 0, got -3"},
           // Names and values the core decides are refused by the parser too, before any file is read.
           {"distances --manifest m.tsv --out d.csv --method dtw", "lieshape: error: --method: unknown method 'dtw'"},
           {"distances --manifest m.tsv --out d.csv --curves quats", "lieshape: error: --curves: unknown curve kind 'quats'"},
           {"distances --manifest m.tsv --out d.csv --heading none", "lieshape: error: --heading: unknown heading option"},
           {"distances --manifest m.tsv --out d.csv --lambda -1", "lieshape: error: --lambda: must be finite and >= 0"},
           {"distances --manifest m.tsv --out d.csv --depth 1000", "lieshape: error: --depth 1000 needs 40.8 GiB"},
           {"distances --manifest m.tsv --out d.csv --shard 0/2", "lieshape: error: --shard: '0/2': I must be between"},
           {"demo --samples 1", "lieshape: error: --samples: must be >= 2, got 1"},
           {"demo --seed -1", "lieshape: error: --seed: must be >= 0, got -1"},
           {"evaluate --manifest m.tsv --pca 0", "lieshape: error: --pca: must be >= 1, got 0"},
           {"convert in.bvh --out o.amc --order XXY", "lieshape: error: --order: 'XXY' is not a permutation of XYZ"},
           {"convert in.bvh --out o.amc --names cmu", "lieshape: error: --names: unknown joint names 'cmu'"}}) {
    r = run(args);
    EXPECT_EQ(r.status, 2 << 8) << args << "\n" << r.out;
    EXPECT_EQ(r.out.rfind(message, 0), 0u) << args << "\n" << r.out;
  }
  r = run("align --help");
  EXPECT_EQ(r.status, 0) << r.out;
  // A flag not given keeps the preset's value, so the help names those (the default preset's SRVT
  // normalisation is per-factor, not the struct's product).
  EXPECT_EQ(r.out.find("TEXT=product"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SRVT normalisation: product (2.12) or per-factor (default: the preset's, per-factor for default, "
                       "per-factor for thesis)"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(default: the preset's, squared for default, sum-of-norms for thesis)"), std::string::npos) << r.out;
  EXPECT_NE(run("demo --help").out.find("TEXT=product"), std::string::npos);  // no preset there: the flag's own
  // --version: the project's version (CMakeLists.txt), the same as the npm package's.
  r = run("--version");
  EXPECT_EQ(r.status, 0) << r.out;
  std::ifstream package(std::string(LIESHAPE_SOURCE_DIR) + "/package.json");
  EXPECT_EQ(r.out, "lieshape " + nlohmann::json::parse(package)["version"].get<std::string>() + "\n");
}

TEST(Cli, DemoRunsWithoutInput) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const CliRun r = run("demo");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("d_S*"), std::string::npos) << r.out;
}

// A short output that the disk refuses (here /dev/full) is an error, not lost in the stream's
// buffer at exit with status 0; so is a report on a full standard output.
TEST(Cli, AnOutputTheDiskRefusesIsAnError) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  LIESHAPE_SHARED_FILE(asf, "data/cmu/subjects/16/16.asf");
  CliRun r = run("joints " + asf + " --out /dev/full");
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  EXPECT_NE(r.out.find("lieshape: error: error while writing '/dev/full' (disk full?)"), std::string::npos) << r.out;
  r = run("joints " + asf + " --out - >/dev/full");
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  r = run("demo --samples 20 >/dev/full");
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  ASSERT_EQ(run("joints " + asf + " --out /dev/null").status, 0);  // a device that takes it
}
