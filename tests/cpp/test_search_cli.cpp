// `lieshape search` end to end: a manifest of three CMU jumps, the first row's window searched
// in the other two whole files; the R.tsv format, --top, --samples-per-second, and errors for a bad
// --query or rate.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "file_text.hpp"
#include "cli_runner.hpp"
#include "test_support.hpp"

namespace {

using lieshape::testutil::slurp;

std::vector<std::vector<std::string>> rows(const std::string& tsv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(tsv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    out.push_back(f);
  }
  return out;
}

}  // namespace

TEST(SearchCli, FindsTheJumpsInWholeFiles) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(cmu_manifest, "data/cmu/thesis_motions.tsv");
  const std::string cmu = std::filesystem::path(cmu_manifest).parent_path().string();
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_search_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string manifest = (dir / "m.tsv").string(), out = (dir / "r.tsv").string();
  std::ofstream(manifest) << "label\tamc\tasf\tstart\tend\n"
                          << "jump\t" << cmu << "/subjects/16/16_05.amc\t" << cmu << "/subjects/16/16.asf\t90\t220\n"
                          << "jump\t" << cmu << "/subjects/16/16_06.amc\t" << cmu << "/subjects/16/16.asf\t200\t330\n"
                          << "jump\t" << cmu << "/subjects/13/13_11.amc\t" << cmu << "/subjects/13/13.asf\t190\t320\n";
  const auto r = lieshape::testutil::run_cli("search --manifest " + manifest + " --query 0 --top 2 --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto t = rows(slurp(out));
  ASSERT_EQ(t.size(), 5u) << slurp(out);
  EXPECT_EQ(t[0], (std::vector<std::string>{"amc", "start", "end", "distance"}));
  const int jump[2][2] = {{200, 330}, {190, 320}};
  for (int clip = 0; clip < 2; ++clip) {
    const auto& best = t[1 + 2 * clip];
    const auto& second = t[2 + 2 * clip];
    EXPECT_NE(best[0].find(clip == 0 ? "16_06.amc" : "13_11.amc"), std::string::npos);
    EXPECT_EQ(best[0], second[0]);
    const int s = std::stoi(best[1]), e = std::stoi(best[2]);
    EXPECT_TRUE(s < jump[clip][1] && jump[clip][0] < e) << best[1] << " " << best[2];
    EXPECT_LE(std::stod(best[3]), std::stod(second[3]));
    const int s2 = std::stoi(second[1]), e2 = std::stoi(second[2]);
    EXPECT_TRUE(e2 <= s || e <= s2) << "windows overlap";
  }
  // A clip that cannot be searched (a damaged AMC): its row reads -1 -1 nan, the others are
  // searched, and the exit status is not 0.
  const std::string damaged = (dir / "damaged.amc").string(), partial = (dir / "partial.tsv").string();
  std::ofstream(damaged) << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 zero\n";
  std::ofstream(partial) << "label\tamc\tasf\tstart\tend\n"
                         << "jump\t" << cmu << "/subjects/16/16_05.amc\t" << cmu << "/subjects/16/16.asf\t90\t220\n"
                         << "jump\t" << damaged << "\t" << cmu << "/subjects/16/16.asf\t-\t-\n"
                         << "jump\t" << cmu << "/subjects/16/16_06.amc\t" << cmu << "/subjects/16/16.asf\t-\t-\n";
  const auto some = lieshape::testutil::run_cli("search --manifest " + partial + " --query 0 --quiet --out " + out);
  EXPECT_NE(some.status, 0) << some.out;
  EXPECT_NE(some.out.find("partial.tsv:3: amc: "), std::string::npos) << some.out;
  EXPECT_NE(some.out.find("1 of 2 clips could not be searched"), std::string::npos) << some.out;
  const auto p = rows(slurp(out));
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], (std::vector<std::string>{damaged, "-1", "-1", "nan"}));
  EXPECT_TRUE(std::stoi(p[2][1]) < 330 && 200 < std::stoi(p[2][2])) << p[2][1] << " " << p[2][2];  // 16_06's jump
  // --samples-per-second: at every frame (120) the jumps are found too, and a bad rate is named.
  const auto every = lieshape::testutil::run_cli("search --manifest " + manifest +
                                                 " --query 0 --samples-per-second 120 --quiet --out " + out);
  ASSERT_EQ(every.status, 0) << every.out;
  const auto f = rows(slurp(out));
  ASSERT_EQ(f.size(), 3u);
  for (int clip = 0; clip < 2; ++clip)
    EXPECT_TRUE(std::stoi(f[1 + clip][1]) < jump[clip][1] && jump[clip][0] < std::stoi(f[1 + clip][2]));
  EXPECT_NE(f[1][3], t[1][3]) << "the rate changes the comparison";
  const auto rate = lieshape::testutil::run_cli("search --manifest " + manifest + " --query 0 --samples-per-second 0 --out " + out);
  EXPECT_EQ(rate.status, 2 << 8) << "a value out of the flag's range is the option parser's";
  EXPECT_NE(rate.out.find("lieshape: error: --samples-per-second: must be from 1/60 (one sample a minute) to 100000, got 0"), std::string::npos) << rate.out;
  // A query of a few frames is compared at a few samples: a warning says so and which rate helps.
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  const std::string short_query = (dir / "short.tsv").string();
  std::ofstream(short_query) << "label\tamc\tasf\tstart\tend\n"
                             << "jump\t" << cmu << "/subjects/16/16_05.amc\t" << cmu << "/subjects/16/16.asf\t100\t106\n"
                             << "jump\t" << cmu << "/subjects/16/16_06.amc\t" << cmu << "/subjects/16/16.asf\t-\t-\n";
  auto few = lieshape::testutil::run_cli("search --manifest " + short_query + " --query 0 --quiet --out " + out);
  ASSERT_EQ(few.status, 0) << few.out;
  EXPECT_NE(few.out.find("warning: the query (" + short_query + ":2) has 6 frames and is compared at 2 samples at 30 "
                         "samples per second"),
            std::string::npos)
      << few.out;
  EXPECT_NE(few.out.find("Give --samples-per-second 120 to compare it at 6 samples"), std::string::npos) << few.out;
  // At every frame no finer rate helps, but 6 frames are still few: the warning says that instead.
  few = lieshape::testutil::run_cli("search --manifest " + short_query + " --query 0 --quiet --samples-per-second 120 --out " + out);
  EXPECT_EQ(few.out.find("--samples-per-second"), std::string::npos) << few.out;
  EXPECT_NE(few.out.find("warning: the query (" + short_query + ":2) has only 6 frames"), std::string::npos) << few.out;
  const auto bad = lieshape::testutil::run_cli("search --manifest " + manifest + " --query 3 --out " + out);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("has 3 data rows"), std::string::npos) << bad.out;
  std::filesystem::remove_all(dir);
}

// No output overwrites an input: a manifest or a clip given as --out is refused (exit 1, the file
// unchanged), by `distances` and `search` alike; and a range of a row that is not the query must
// still lie in its file (the whole file is searched).
TEST(SearchCli, OutputsNeverOverwriteInputsAndEveryRowsRangeIsChecked) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(asf16, "data/cmu/subjects/16/16.asf");
  namespace fs = std::filesystem;
  const std::string d = fs::path(asf16).parent_path().string();
  const fs::path tmp = fs::temp_directory_path() / ("lieshape_out_guard_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  fs::copy_file(d + "/16.asf", tmp / "16.asf");
  fs::copy_file(d + "/16_05.amc", tmp / "16_05.amc");
  fs::copy_file(d + "/16_06.amc", tmp / "16_06.amc");
  const std::string manifest = (tmp / "m.tsv").string();
  {
    std::ofstream m(manifest);
    m << "label\tamc\tasf\tstart\tend\n"
      << "jump\t" << (tmp / "16_05.amc").string() << "\t" << (tmp / "16.asf").string() << "\t100\t230\n"
      << "jump\t" << (tmp / "16_06.amc").string() << "\t" << (tmp / "16.asf").string() << "\t-\t-\n";
  }
  const std::string manifest_text = slurp(manifest), amc_text = slurp((tmp / "16_06.amc").string());
  for (const std::string& cmd : {std::string("distances --quiet --manifest ") + manifest,
                                 std::string("search --quiet --query 0 --manifest ") + manifest}) {
    for (const std::string& victim : {manifest, (tmp / "16_06.amc").string(), (tmp / "16.asf").string()}) {
      const auto r = lieshape::testutil::run_cli(cmd + " --out " + victim);
      EXPECT_NE(r.status, 0) << cmd << " --out " << victim;
      EXPECT_NE(r.out.find("is one of the inputs"), std::string::npos) << r.out;
    }
  }
  EXPECT_EQ(slurp(manifest), manifest_text);
  EXPECT_EQ(slurp((tmp / "16_06.amc").string()), amc_text);
  // A cap a clip exceeds is noted (the whole 16_06 is compared at 103 samples at 30 per second).
  const auto capped = lieshape::testutil::run_cli("distances --quiet --max-samples 40 --manifest " + manifest + " --out -");
  EXPECT_EQ(capped.status, 0) << capped.out;
  EXPECT_NE(capped.out.find("note: 1 clip(s) would be compared at more than --max-samples 40 samples at 30 per second "
                            "(the longest, 16_06.amc, at "),
            std::string::npos)
      << capped.out;
  EXPECT_EQ(lieshape::testutil::run_cli("distances --quiet --manifest " + manifest + " --out -").out.find("note:"),
            std::string::npos);
  // A symbolic link to an input is the input.
  fs::create_symlink(tmp / "m.tsv", tmp / "link.tsv");
  const auto linked = lieshape::testutil::run_cli("distances --quiet --manifest " + manifest + " --out " + (tmp / "link.tsv").string());
  EXPECT_NE(linked.status, 0) << linked.out;
  EXPECT_EQ(slurp(manifest), manifest_text);
  // The second row's range ends past its file: named, its row -1 -1 nan, exit 1.
  {
    std::ofstream m(manifest);
    m << "label\tamc\tasf\tstart\tend\n"
      << "jump\t" << (tmp / "16_05.amc").string() << "\t" << (tmp / "16.asf").string() << "\t100\t230\n"
      << "jump\t" << (tmp / "16_06.amc").string() << "\t" << (tmp / "16.asf").string() << "\t0\t100000\n";
  }
  const auto r = lieshape::testutil::run_cli("search --quiet --query 0 --manifest " + manifest + " --out -");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("are not a range of >= 2 of its"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-1\t-1\tnan"), std::string::npos) << r.out;
  fs::remove_all(tmp);
}

// Option values the parser refuses (exit status 2, as --threads -1): --top 0, a rate out of the
// policy's range, and empty numbers ('' was taken as 0: row 0 searched, or "--top must be >= 1,
// got 0"). --top near INT_MAX gives the windows that fit (it gave the header only). A query row
// whose clip cannot be built is named by its manifest line; --joints is the one of `distances`
// (cli/joints_flag.hpp) and gives its distance for the window found.
TEST(SearchCli, OptionsAreCheckedByTheParserAndJointsAreThoseOfDistances) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(asf16, "data/cmu/subjects/16/16.asf");
  const std::string d = std::filesystem::path(asf16).parent_path().string();
  const auto dir = std::filesystem::temp_directory_path() / ("lieshape_search_opts_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string manifest = (dir / "m.tsv").string();
  std::ofstream(manifest) << "label\tamc\tasf\tstart\tend\n"
                          << "jump\t" << d << "/16_05.amc\t" << d << "/16.asf\t90\t220\n"
                          << "jump\t" << d << "/16_06.amc\t" << d << "/16.asf\t-\t-\n";
  const std::string base = "search --quiet --manifest " + manifest + " --out - ";
  for (const std::string& bad : {std::string("--query 0 --top 0"), std::string("--query 0 --top ''"),
                                 std::string("--query ''"), std::string("--query 0 --samples-per-second -1"),
                                 std::string("--query 0 --samples-per-second nan"), std::string("--query 0x1")}) {
    const auto r = lieshape::testutil::run_cli(base + bad);
    EXPECT_EQ(r.status, 2 << 8) << bad << ": " << r.out;
    EXPECT_EQ(r.out.find("amc\tstart"), std::string::npos) << bad << ": nothing is searched";
  }
  EXPECT_NE(lieshape::testutil::run_cli(base + "--query ''").out.find("--query: '' is not a whole number"),
            std::string::npos);
  const auto many = lieshape::testutil::run_cli(base + "--query 0 --top 2147483647");
  ASSERT_EQ(many.status, 0) << many.out;
  const auto t = rows(many.out);
  ASSERT_GE(t.size(), 3u) << many.out;
  EXPECT_EQ(t[1][1], "199") << many.out;  // 16_06's jump first, as with --top 1
  // --joints: the found window's distance is `distances --joints` of the query and that window.
  const auto two = lieshape::testutil::run_cli(base + "--query 0 --joints lhumerus,rhumerus");
  ASSERT_EQ(two.status, 0) << two.out;
  const auto w = rows(two.out);
  ASSERT_EQ(w.size(), 2u) << two.out;
  const std::string cut = (dir / "cut.tsv").string();
  std::ofstream(cut) << "label\tamc\tasf\tstart\tend\n"
                     << "jump\t" << d << "/16_05.amc\t" << d << "/16.asf\t90\t220\n"
                     << "jump\t" << d << "/16_06.amc\t" << d << "/16.asf\t" << w[1][1] << "\t" << w[1][2] << "\n";
  const auto dist = lieshape::testutil::run_cli("distances --quiet --method dp --joints lhumerus,rhumerus --manifest " +
                                                cut + " --out -");
  ASSERT_EQ(dist.status, 0) << dist.out;
  const std::string csv_row = rows(dist.out).at(1).at(0);  // "16_05.amc,0,D" (D.csv has no tabs)
  const double expected = std::stod(csv_row.substr(csv_row.rfind(',') + 1));
  EXPECT_NEAR(std::stod(w[1][3]), expected, 1e-8 * expected) << dist.out;
  const auto all = lieshape::testutil::run_cli(base + "--query 0");
  EXPECT_NE(rows(all.out).at(1).at(3), w[1][3]) << "the joints change the distance";
  const auto none = lieshape::testutil::run_cli(base + "--query 0 --joints ,");
  EXPECT_EQ(none.status, 2 << 8);
  EXPECT_NE(none.out.find("--joints: ',' names no joint"), std::string::npos) << none.out;
  // A query range beyond its file: the manifest line is named.
  const std::string far = (dir / "far.tsv").string();
  std::ofstream(far) << "label\tamc\tasf\tstart\tend\n"
                     << "jump\t" << d << "/16_05.amc\t" << d << "/16.asf\t90\t40000\n"
                     << "jump\t" << d << "/16_06.amc\t" << d << "/16.asf\t-\t-\n";
  const auto beyond = lieshape::testutil::run_cli("search --quiet --query 0 --manifest " + far + " --out -");
  EXPECT_EQ(beyond.status, 1 << 8);
  EXPECT_NE(beyond.out.find("lieshape: error: " + far + ":2: query: clip 16_05.amc"), std::string::npos) << beyond.out;
  // A row that cannot be searched, written to stdout: "the output", not a file named '-'.
  const std::string partial = (dir / "partial.tsv").string(), damaged = (dir / "damaged.amc").string();
  std::ofstream(damaged) << ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 zero\n";
  std::ofstream(partial) << "label\tamc\tasf\tstart\tend\n"
                         << "jump\t" << d << "/16_05.amc\t" << d << "/16.asf\t90\t220\n"
                         << "jump\t" << damaged << "\t" << d << "/16.asf\t-\t-\n";
  const auto some = lieshape::testutil::run_cli("search --quiet --query 0 --manifest " + partial + " --out -");
  EXPECT_NE(some.out.find("their rows in the output read -1 -1 nan"), std::string::npos) << some.out;
  std::filesystem::remove_all(dir);
}

// --threads: a clip taken when fewer clips are left than threads is searched on the threads left
// over (one recording and --threads 2; two and --threads 3), and the rows are those of one thread.
TEST(SearchCli, ThreadsWithinAClipGiveTheRowsOfOneThread) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(cmu_manifest, "data/cmu/thesis_motions.tsv");
  const std::string cmu = std::filesystem::path(cmu_manifest).parent_path().string();
  const auto dir = lieshape::testutil::test_temp_dir("search_cli_threads");
  const std::string one = (dir / "one.tsv").string(), two = (dir / "two.tsv").string();
  const std::string query = "jump\t" + cmu + "/subjects/16/16_05.amc\t" + cmu + "/subjects/16/16.asf\t90\t220\n";
  std::ofstream(one) << "label\tamc\tasf\tstart\tend\n"
                     << query << "walk\t" << cmu << "/subjects/16/16_06.amc\t" << cmu << "/subjects/16/16.asf\t-\t-\n";
  std::ofstream(two) << "label\tamc\tasf\tstart\tend\n"
                     << query << "walk\t" << cmu << "/subjects/16/16_06.amc\t" << cmu << "/subjects/16/16.asf\t-\t-\n"
                     << "jump\t" << cmu << "/subjects/13/13_11.amc\t" << cmu << "/subjects/13/13.asf\t-\t-\n";
  for (const auto& [manifest, threads] : {std::pair{one, 2}, std::pair{two, 3}}) {
    const std::string base = "search --quiet --query 0 --top 3 --manifest " + manifest + " --out - --threads ";
    const auto serial = lieshape::testutil::run_cli(base + "1");
    ASSERT_EQ(serial.status, 0) << serial.out;
    EXPECT_EQ(rows(serial.out).size(), manifest == one ? 4u : 7u) << serial.out;
    const auto parallel = lieshape::testutil::run_cli(base + std::to_string(threads));
    ASSERT_EQ(parallel.status, 0) << parallel.out;
    EXPECT_EQ(parallel.out, serial.out) << manifest << " --threads " << threads;
  }
}
