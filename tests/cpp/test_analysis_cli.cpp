// `lieshape analyze` end to end: the report on the thesis's DP depth-10 matrix against the sklearn
// oracle numbers (see test_analysis_reference.cpp for their provenance), the report on the small
// oracle matrix against the library, and clear errors for bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "analysis/analysis_pipeline.hpp"
#include "analysis/distance_csv.hpp"
#include "test_analysis_fixture.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {

using testutil::CliRun;
CliRun run(const std::string& args) { return testutil::run_cli(args); }

std::string temp_path(const std::string& name) {
  const auto dir = testutil::test_temp_dir("test_analysis_cli");
  return (dir / name).string();
}

std::string temp_file(const std::string& name, const std::string& contents) {
  const std::string path = temp_path(name);
  std::ofstream(path) << contents;
  return path;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The 14 oracle points as a named CSV and a manifest whose labels are kTrue; motion i is "m<i>.amc".
struct SmallStudy {
  std::string csv, manifest;
};

SmallStudy small_study() {
  analysis::NamedDistanceMatrix m;
  m.values = testana::euclidean_oracle_matrix();
  std::string manifest = "label\tamc\tasf\tstart\tend\n";
  for (int i = 0; i < 14; ++i) {
    m.names.push_back("m" + std::to_string(i) + ".amc");
    manifest += "group " + std::to_string(oracle::kTrue[i]) + "\tsub/m" + std::to_string(i) + ".amc\tsub/s.asf\t0\t10\n";
  }
  return {temp_file("small.csv", analysis::write_distance_csv(m)), temp_file("small.tsv", manifest)};
}

#define REQUIRE_CLI() \
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH

// A manifest of three of small_study's motions, of two labels.
constexpr const char* kThreeOfTwoLabels = "label\tamc\tasf\nA\tm1.amc\ts.asf\nB\tm5.amc\ts.asf\nA\tm2.amc\ts.asf\n";

}  // namespace

TEST(AnalyzeCli, ThesisDpDepth10ReportMatchesSklearnOracle) {
  REQUIRE_CLI();
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  LIESHAPE_SHARED_FILE(csv, "reference/thesis/dp_depth10.csv");
  const std::string out = temp_path("dp10.json");
  const CliRun r = run("analyze " + csv + " --manifest " + manifest + " --pca 4 --k 5 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = read_json(out);
  ASSERT_EQ(j["motions"].size(), 35u);
  EXPECT_EQ(j["motions"][0], "16_05.amc");
  EXPECT_EQ(j["labels"][34], "Climb Stairs");
  EXPECT_NEAR(j["raw"]["silhouette_true_labels"].get<double>(), 0.14716307771691126, 1e-12);
  EXPECT_NEAR(j["pca_cosine"]["silhouette_true_labels"].get<double>(), 0.79560015163757014, 1e-9);
  EXPECT_NEAR(j["raw"]["kmedoids_exhaustive"]["adjusted_rand_index"].get<double>(), 0.78607382550335569, 1e-12);
  EXPECT_NEAR(j["pca_cosine"]["kmedoids_exhaustive"]["adjusted_rand_index"].get<double>(), 0.94994700270875043, 1e-12);
  EXPECT_EQ(j["raw"]["kmedoids"]["labels"].size(), 35u);
  EXPECT_EQ(j["raw"]["kmedoids"]["medoids"].size(), 5u);
  ASSERT_EQ(j["raw"]["cmds"]["coordinates"].size(), 35u);
  EXPECT_EQ(j["raw"]["cmds"]["coordinates"][0].size(), 2u);
  EXPECT_LT(j["raw"]["cmds"]["most_negative_eigenvalue"].get<double>(), 0.0);  // DP distance: not Euclidean
}

TEST(AnalyzeCli, ReportEqualsTheLibraryPipeline) {
  REQUIRE_CLI();
  const SmallStudy s = small_study();
  const std::string out = temp_path("small.json");
  const CliRun r = run("analyze " + s.csv + " --manifest " + s.manifest + " --pca 3 --k 4 --seed 9 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = read_json(out);
  analysis::AnalysisOptions o;
  o.pca_components = 3;
  o.k = 4;
  o.init = analysis::KMedoidsInit::Random;  // --seed without --init
  o.seed = 9;
  const analysis::AnalysisReport expected =
      analysis::analyze_distance_matrix(testana::euclidean_oracle_matrix(), testana::labels(oracle::kTrue), o);
  EXPECT_EQ(j["options"]["init"], "random");
  EXPECT_NEAR(j["raw"]["silhouette_true_labels"].get<double>(), oracle::kSilTrue[0], 1e-12);
  EXPECT_EQ(j["raw"]["kmedoids"]["labels"].get<std::vector<int>>(), expected.raw.fasterpam.clustering.labels);
  EXPECT_EQ(j["pca_cosine"]["kmedoids"]["medoid_indices"].get<std::vector<int>>(),
            expected.pca_cosine.fasterpam.clustering.medoids);
  EXPECT_EQ(j["raw"]["kmedoids_exhaustive"]["medoids"],
            (std::vector<std::string>{"m2.amc", "m5.amc", "m9.amc", "m13.amc"}));  // kPamDk4Medoids
  EXPECT_NEAR(j["raw"]["cmds"]["coordinates"][3][1].get<double>(), expected.raw.mds.coordinates(3, 1), 1e-12);
}

TEST(AnalyzeCli, BadInputGetsClearErrors) {
  REQUIRE_CLI();
  const SmallStudy s = small_study();
  auto expect_error = [](const std::string& args, const std::string& needle) {
    const CliRun r = run(args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_NE(r.out.find(needle), std::string::npos) << args << "\n" << r.out;
  };
  // Out of every range: an option error (exit status 2), as --threads -1.
  for (const char* flag : {"--k", "--pca", "--mds-dims"}) {
    const CliRun zero = run("analyze " + s.csv + " --manifest " + s.manifest + " " + flag + " 0 --out -");
    EXPECT_EQ(zero.status, 2 * 256) << flag << "\n" << zero.out;
    EXPECT_NE(zero.out.find(std::string(flag) + ": must be >= 1, got 0"), std::string::npos) << zero.out;
  }
  expect_error("analyze " + s.csv + " --manifest " + s.manifest + " --k 15 --out -", "--k 15 must be in [1, 14]");
  expect_error("analyze " + s.csv + " --manifest " + s.manifest + " --pca 20 --out -", "--pca 20 must be in [1, 14]");
  expect_error("analyze " + s.csv + " --manifest " + s.manifest + " --init kmeans++ --out -",
               "--init: must be one of build, random; got 'kmeans++'");
  // Unsigned options would wrap -1 to 2^64 - 1, and clamp a larger number to it, in silence.
  for (const char* flag : {"--seed", "--exhaustive-limit"})
    for (const char* value : {"-1", "99999999999999999999999", "1e3"})
      expect_error("analyze " + s.csv + " --manifest " + s.manifest + " " + flag + " " + value + " --out -",
                   std::string(flag) + ": must be a whole number from 0 to 18446744073709551615, got " + value);
  const std::string extra = temp_file("extra.tsv", "label\tamc\tasf\tstart\tend\nA\tm1.amc\ts.asf\t0\t5\n"
                                                   "B\tx/unknown.amc\ts.asf\t0\t5\nA\tm2.amc\ts.asf\t0\t5\n");
  expect_error("analyze " + s.csv + " --manifest " + extra + " --out -", "no motion named 'unknown.amc'");
  const std::string bad_csv = temp_file("bad.csv", "motion,a.amc,b.amc\na.amc,0,1\nb.amc,1,zero\n");
  expect_error("analyze " + bad_csv + " --manifest " + s.manifest + " --out -",
               "bad.csv:3: column 3 (b.amc): 'zero' is not a number");
  const std::string asym = temp_file("asym.csv", "motion,a.amc,b.amc\na.amc,0,1\nb.amc,2,0\n");
  expect_error("analyze " + asym + " --manifest " + s.manifest + " --out -", "not symmetric");
  const std::string bad_manifest = temp_file("bad.tsv", "label\tamc\n");
  expect_error("analyze " + s.csv + " --manifest " + bad_manifest + " --out -", "bad.tsv:1");
  expect_error("analyze " + temp_path("missing.csv") + " --manifest " + s.manifest + " --out -", "cannot open");
  // Degenerate matrices: one motion, all distances 0, distances whose squares overflow.
  const std::string two = temp_file("two.tsv", "label\tamc\tasf\tstart\tend\nA\ta.amc\ts.asf\t0\t5\nB\tb.amc\ts.asf\t0\t5\n");
  // One motion: said first, whatever the options (the default --k 5 is no mistake of the user's).
  for (const std::string options : {" --k 1 --pca 1 --mds-dims 1", ""})
    expect_error("analyze " + temp_file("one.csv", "motion,a.amc\na.amc,0\n") + " --manifest " +
                     temp_file("a.tsv", "label\tamc\tasf\tstart\tend\nA\ta.amc\ts.asf\t0\t5\n") + options + " --out -",
                 "a.tsv lists 1 motion; an analysis needs at least 2");
  expect_error("analyze " + temp_file("zero.csv", "motion,a.amc,b.amc\na.amc,0,0\nb.amc,0,0\n") + " --manifest " + two +
                   " --k 2 --out -",
               "zero.csv: analyze: every distance is 0");
  expect_error("analyze " + temp_file("huge.csv", "motion,a.amc,b.amc\na.amc,0,1e308\nb.amc,1e308,0\n") + " --manifest " + two +
                   " --k 2 --out -",
               "huge.csv: analyze: the distance 1e308 between the motions of rows 0 and 1 (zero-based) is above 1e150");
  // A single label: the silhouette is undefined and reported as null, not a made-up number.
  std::string one = "label\tamc\tasf\tstart\tend\n";
  for (int i = 0; i < 14; ++i) one += "all\tm" + std::to_string(i) + ".amc\ts.asf\t0\t5\n";
  const std::string out = temp_path("one.json");
  const CliRun r = run("analyze " + s.csv + " --manifest " + temp_file("one.tsv", one) + " --k 3 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(read_json(out)["raw"]["silhouette_true_labels"].is_null());
}

TEST(AnalyzeCli, ASubsetNamesTheMotionsLeftOutAndSmallStudiesTakeOnePcaComponentPerMotion) {
  REQUIRE_CLI();
  const SmallStudy s = small_study();
  // Three of the 14 motions: the other 11 are named on stderr, and --pca defaults to min(4, n) = 3.
  const std::string three = temp_file("three.tsv", kThreeOfTwoLabels);
  const std::string out = temp_path("three.json");
  const CliRun r = run("analyze " + s.csv + " --manifest " + three + " --k 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("has 11 motions that " + three + " does not list, left out: m0.amc, m3.amc, m4.amc, m6.amc"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("m1.amc,"), std::string::npos) << r.out;  // listed motions are not reported
  const nlohmann::json j = read_json(out);
  const CliRun given = run("analyze " + s.csv + " --manifest " + three + " --k 2 --pca 3 --out " + out + ".3");
  ASSERT_EQ(given.status, 0) << given.out;
  EXPECT_EQ(j["pca_cosine"], read_json(out + ".3")["pca_cosine"]);
  // Given explicitly, a count above n is still an error.
  const CliRun four = run("analyze " + s.csv + " --manifest " + three + " --k 2 --pca 4 --out -");
  EXPECT_NE(four.status, 0);
  EXPECT_NE(four.out.find("--pca 4 must be in [1, 3]"), std::string::npos) << four.out;
  // The whole matrix: no note.
  const CliRun all = run("analyze " + s.csv + " --manifest " + s.manifest + " --out " + out);
  ASSERT_EQ(all.status, 0) << all.out;
  EXPECT_EQ(all.out.find("left out"), std::string::npos) << all.out;
}

TEST(AnalyzeCli, ASubsetRowOfAFileNamedByItsPathUsesThatFilesRow) {
  REQUIRE_CLI();
  // D.csv of a run x/take.bvh and a jump take.bvh (named by their paths, as `distances` names
  // them), a run r.amc and two walks; the jump sits among the walks. Runs and walks are 1 apart
  // within, 5 across: with the run's own row every silhouette is (5 - 1) / 5.
  const std::string csv = temp_file("take.csv",
                                    "motion,x/take.bvh,take.bvh,r.amc,w1.amc,w2.amc\n"
                                    "x/take.bvh,0,5,1,5,5\n"
                                    "take.bvh,5,0,5,1,1\n"
                                    "r.amc,1,5,0,5,5\n"
                                    "w1.amc,5,1,5,0,1\n"
                                    "w2.amc,5,1,5,1,0\n");
  // Without the jump, the subset's own name of x/take.bvh is take.bvh: the jump's row.
  const std::string runs = temp_file("take.tsv", "label\tamc\tasf\nRun\tx/take.bvh\t-\nRun\tr.amc\tr.asf\n"
                                                 "Walk\tw1.amc\tw.asf\nWalk\tw2.amc\tw.asf\n");
  const std::string out = temp_path("take.json");
  const CliRun r = run("analyze " + csv + " --manifest " + runs + " --k 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("left out: take.bvh\n"), std::string::npos) << r.out;
  const nlohmann::json j = read_json(out);
  EXPECT_EQ(j["motions"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"x/take.bvh", "r.amc", "w1.amc", "w2.amc"}));
  EXPECT_NEAR(j["raw"]["silhouette_true_labels"].get<double>(), 0.8, 1e-12);
  // Another take.bvh is neither of D.csv's: refused, naming the line and both.
  const std::string other = temp_file("take_z.tsv", "label\tamc\tasf\nRun\tr.amc\tr.asf\nRun\tz/take.bvh\t-\n");
  const CliRun z = run("analyze " + csv + " --manifest " + other + " --k 2 --out -");
  EXPECT_EQ(z.status, 256) << z.out;  // exit status 1: not a command-line mistake
  EXPECT_NE(z.out.find("take_z.tsv:3: amc: " + csv + " has no motion named 'take.bvh' for 'z/take.bvh'; its motions "
                       "of that file name are 'x/take.bvh', 'take.bvh'"),
            std::string::npos)
      << z.out;
}

TEST(AnalyzeCli, KDefaultsToTheNumberOfLabelsAndABomIsRead) {
  REQUIRE_CLI();
  const SmallStudy s = small_study();
  // 3 motions of 2 labels: k 2 (the default 5 refused every matrix of fewer than 5 motions).
  const std::string three = temp_file("k3.tsv", kThreeOfTwoLabels);
  const std::string out = temp_path("k3.json");
  const CliRun r = run("analyze " + s.csv + " --manifest " + three + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read_json(out)["options"]["k"], 2);
  EXPECT_EQ(read_json(out)["raw"]["kmedoids"]["medoids"].size(), 2u);
  // The 14 oracle points have 4 labels (kTrue).
  const CliRun all = run("analyze " + s.csv + " --manifest " + s.manifest + " --out " + out);
  ASSERT_EQ(all.status, 0) << all.out;
  EXPECT_EQ(read_json(out)["options"]["k"], 4);
  // Given explicitly, k above n is still an error of the run.
  const CliRun four = run("analyze " + s.csv + " --manifest " + three + " --k 4 --out -");
  EXPECT_EQ(four.status, 256) << four.out;
  EXPECT_NE(four.out.find("--k 4 must be in [1, 3] for 3 motions"), std::string::npos) << four.out;
  // A D.csv saved with a UTF-8 BOM (as Excel saves it) gives the same report.
  std::ifstream in(s.csv, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string bom = temp_file("bom.csv", "\xEF\xBB\xBF" + text.str());
  const CliRun with_bom = run("analyze " + bom + " --manifest " + three + " --out " + out + ".bom");
  ASSERT_EQ(with_bom.status, 0) << with_bom.out;
  nlohmann::json a = read_json(out + ".bom"), b;
  ASSERT_EQ(run("analyze " + s.csv + " --manifest " + three + " --out " + out).status, 0);
  b = read_json(out);
  a.erase("distances");
  b.erase("distances");
  EXPECT_EQ(a, b);
}
