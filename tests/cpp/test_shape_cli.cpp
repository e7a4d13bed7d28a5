// `lieshape mean`, `lieshape modes` and `lieshape align --preset` end to end on three CMU clips
// (the thesis manifest's "Climb Stairs" rows): `align --preset P MEAN.csv DIR/x.csv` reproduces
// the distances the mean reports, and the files are what the library computes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include "io/curve_csv.hpp"
#include "test_support.hpp"
#include "file_text.hpp"

using lieshape::testutil::run_cli;

namespace {

using lieshape::testutil::slurp;  // the file's text, "" when it cannot be read

std::vector<std::vector<std::string>> tsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> row;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, '\t');) row.push_back(f);
    rows.push_back(row);
  }
  return rows;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto d = lieshape::testutil::test_temp_dir("shape_cli") / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(ShapeCli, MeanWritesCurvesThatAlignReproduces) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
#ifdef LIESHAPE_UNDER_SANITIZER
  const std::vector<std::string> presets{"default"};
#else
  const std::vector<std::string> presets{"default", "thesis"};  // 7.7 s CPU for the whole file
#endif
  for (const std::string& preset : presets) {
    const auto dir = temp_dir("mean_" + preset);
    const auto r = run_cli("mean --manifest " + manifest + " --label 'Climb Stairs' --preset " + preset + " --out " +
                           (dir / "mean.csv").string() + " --aligned " + (dir / "al").string() + " --quiet");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("elastic mean of 3 curves"), std::string::npos) << r.out;
    const auto rows = tsv(slurp(dir / "al" / "distances.tsv"));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"amc", "label", "distance"}));
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const auto a = run_cli("align --preset " + preset + " " + (dir / "mean.csv").string() + " " +
                             (dir / "al" / (rows[i][0] + ".csv")).string());
      ASSERT_EQ(a.status, 0) << a.out;
      double d = -1;
      ASSERT_EQ(std::sscanf(a.out.c_str(), "distance %lf", &d), 1) << a.out;
      // Same computation on curves that went through the CSV (17 significant digits): measured
      // agreement ~1e-14.
      EXPECT_NEAR(d, std::stod(rows[i][2]), 1e-12 * std::max(1.0, d)) << preset << " " << rows[i][0];
    }
    // warps.csv: s, then one non-decreasing warp per input from 0 to 1.
    const std::string warps = slurp(dir / "al" / "warps.csv");
    EXPECT_EQ(warps.substr(0, warps.find('\n')), "s,14_21,14_22,14_23");
    EXPECT_NE(slurp(dir / "al" / "warps.svg").find("<polyline"), std::string::npos);
    const auto history = tsv(slurp(dir / "al" / "history.tsv"));
    ASSERT_GE(history.size(), 2u);
    EXPECT_EQ(history[0][0], "iteration");
  }
}

// Windows of one file are members of their own: each gets its own curve file, named after its
// window (they used to share "16_05_0", one overwriting the other), and align reproduces each.
TEST(ShapeCli, WindowsOfOneFileGetCurveFilesOfTheirOwn) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const std::string d = std::filesystem::path(manifest).parent_path().string() + "/subjects/16/";
  const auto dir = temp_dir("mean_windows");
  std::ofstream(dir / "m.tsv") << "label\tamc\tasf\tstart\tend\nwalk\t" << d << "16_05.amc\t" << d << "16.asf\t90\t220\n"
                               << "walk\t" << d << "16_05.amc\t" << d << "16.asf\t150\t280\nwalk\t" << d << "16_06.amc\t" << d
                               << "16.asf\t0\t130\n";
  const auto r = run_cli("mean --manifest " + (dir / "m.tsv").string() + " --out " + (dir / "mean.csv").string() +
                         " --aligned " + (dir / "al").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = tsv(slurp(dir / "al" / "distances.tsv"));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][0], "16_05_90-220");
  EXPECT_EQ(rows[2][0], "16_05_150-280");
  EXPECT_EQ(rows[3][0], "16_06");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto a = run_cli("align --preset default " + (dir / "mean.csv").string() + " " + (dir / "al" / (rows[i][0] + ".csv")).string());
    ASSERT_EQ(a.status, 0) << a.out;
    double dist = -1;
    ASSERT_EQ(std::sscanf(a.out.c_str(), "distance %lf", &dist), 1) << a.out;
    EXPECT_NEAR(dist, std::stod(rows[i][2]), 1e-12 * std::max(1.0, dist)) << rows[i][0];
  }
}

// Clip names that clash after numbering (two a.amc and an a_1.amc were a_0, a_1, a_1: one curve
// overwritten, two rows a_1), a clip named like the folder's own warps.csv (overwritten by the
// warp table), and --out inside --aligned DIR (the mean replaced by a clip's curve) or an input
// among the folder's files (refused only after the whole computation).
TEST(ShapeCli, MeanGivesEveryClipAFileOfItsOwnAndRefusesCollisionsFirst) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  namespace fs = std::filesystem;
  const fs::path d = fs::path(manifest).parent_path() / "subjects" / "16";
  const auto dir = temp_dir("mean_names");
  fs::create_directories(dir / "x");
  fs::create_directories(dir / "y");
  fs::copy_file(d / "16_45.amc", dir / "x" / "a.amc");
  fs::copy_file(d / "16_46.amc", dir / "y" / "a.amc");
  fs::copy_file(d / "16_35.amc", dir / "a_1.amc");
  fs::copy_file(d / "16_36.amc", dir / "warps.amc");
  const std::string asf = (d / "16.asf").string();
  std::ofstream(dir / "m.tsv") << "label\tamc\tasf\nrun\tx/a.amc\t" << asf << "\nrun\ty/a.amc\t" << asf << "\nrun\ta_1.amc\t"
                               << asf << "\nrun\twarps.amc\t" << asf << "\n";
  const std::string m = " --manifest " + (dir / "m.tsv").string() + " --quiet";
  const auto r = run_cli("mean" + m + " --out " + (dir / "mean.csv").string() + " --aligned " + (dir / "al").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = tsv(slurp(dir / "al" / "distances.tsv"));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> expected{"a_0", "a_1_1", "a_1", "warps_3"};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], expected[i - 1]);
    const auto a = run_cli("align --preset default " + (dir / "mean.csv").string() + " " + (dir / "al" / (rows[i][0] + ".csv")).string());
    ASSERT_EQ(a.status, 0) << a.out;
    double dist = -1;
    ASSERT_EQ(std::sscanf(a.out.c_str(), "distance %lf", &dist), 1) << a.out;
    EXPECT_NEAR(dist, std::stod(rows[i][2]), 1e-12 * std::max(1.0, dist)) << rows[i][0];
  }
  const std::string warps = slurp(dir / "al" / "warps.csv");
  EXPECT_EQ(warps.substr(0, warps.find('\n')), "s,a_0,a_1_1,a_1,warps_3");

  // --out one of the folder's files: refused before anything is written.
  const auto clash = temp_dir("mean_names_out");
  const auto o = run_cli("mean" + m + " --out " + (clash / "a_1.csv").string() + " --aligned " + clash.string());
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.out.find("that --aligned writes"), std::string::npos) << o.out;
  EXPECT_TRUE(fs::is_empty(clash));
  // An input among the folder's files (the manifest as distances.tsv): refused before the mean.
  std::ofstream(clash / "distances.tsv") << "label\tamc\tasf\nrun\t" << (d / "16_45.amc").string() << "\t" << asf << "\nrun\t"
                                         << (d / "16_46.amc").string() << "\t" << asf << "\n";
  const auto in = run_cli("mean --manifest " + (clash / "distances.tsv").string() + " --quiet --out " +
                          (clash / "mean.csv").string() + " --aligned " + clash.string());
  EXPECT_NE(in.status, 0);
  EXPECT_NE(in.out.find("is one of the inputs"), std::string::npos) << in.out;
  EXPECT_FALSE(fs::exists(clash / "mean.csv"));
  EXPECT_FALSE(fs::exists(clash / "warps.csv"));
}

// mean and modes take distances' --joints and --samples-per-second (a rig without upperneck could
// not be averaged; one clip's rate set the class's resolution with no flag to change it).
TEST(ShapeCli, MeanTakesTheJointsAndRateOfDistances) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  namespace fs = std::filesystem;
  const fs::path d = fs::path(manifest).parent_path() / "subjects" / "16";
  const auto dir = temp_dir("mean_joints");
  std::ofstream(dir / "m.tsv") << "label\tamc\tasf\nrun\t" << (d / "16_45.amc").string() << "\t" << (d / "16.asf").string()
                               << "\nrun\t" << (d / "16_46.amc").string() << "\t" << (d / "16.asf").string() << "\n";
  const std::string m = "mean --manifest " + (dir / "m.tsv").string() + " --quiet --out " + (dir / "mean.csv").string();
  auto curve = [&] { return lieshape::io::read_curve_csv(slurp(dir / "mean.csv"), "mean.csv", lieshape::lie::GroupKind::SO3); };
  ASSERT_EQ(run_cli(m).status, 0);
  const auto at30 = curve();
  EXPECT_EQ(at30.group().factors, 21);
  ASSERT_EQ(run_cli(m + " --joints lhumerus,rhumerus,lfemur").status, 0);
  EXPECT_EQ(curve().group().factors, 3);
  ASSERT_EQ(run_cli(m + " --joints available").status, 0);
  EXPECT_EQ(curve().group().factors, 21);
  ASSERT_EQ(run_cli(m + " --samples-per-second 60").status, 0);
  EXPECT_EQ(curve().size() - 1, 2 * (at30.size() - 1));  // the longer clip's duration at 60 instead of 30
  EXPECT_EQ(run_cli(m + " --samples-per-second 0").status, 2 << 8);  // an option error, as --threads -1
  EXPECT_EQ(run_cli(m + " --samples-per-second nan").status, 2 << 8);
  EXPECT_NE(run_cli(m + " --joints ,").status, 0);
  EXPECT_EQ(run_cli("modes --manifest " + (dir / "m.tsv").string() + " --quiet --out " + (dir / "modes").string() +
                    " --joints lfemur --samples-per-second 60").status, 0);
  EXPECT_EQ(lieshape::io::read_curve_csv(slurp(dir / "modes" / "mean.csv"), "mean.csv", lieshape::lie::GroupKind::SO3).group().factors, 1);
}

TEST(ShapeCli, ModesWriteTheTableScoresAndModeCurves) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const auto dir = temp_dir("modes");
  const auto r = run_cli("modes --manifest " + manifest + " --label 'Climb Stairs' --out " + dir.string() +
                         " --components 5 --steps -2,0,2,1,1.0000001 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  // 3 curves have 3 components at the mean (tangent vectors at the mean returned, not centred):
  // the other 2 asked for are not silently dropped from the report.
  EXPECT_NE(r.out.find("3 motions have 3 principal components of nonzero variance (at most n); writing 3, not "
                       "the 5 asked for"), std::string::npos) << r.out;
  const auto pca = tsv(slurp(dir / "pca.tsv"));
  ASSERT_EQ(pca.size(), 4u);  // header + 3 components (3 curves)
  const double e1 = std::stod(pca[1][3]), e2 = std::stod(pca[2][3]), e3 = std::stod(pca[3][3]);
  EXPECT_GE(e1, e2);
  EXPECT_GE(e2, e3);
  EXPECT_NEAR(e1 + e2 + e3, 1.0, 1e-12);
  const auto scores = tsv(slurp(dir / "scores.tsv"));
  ASSERT_EQ(scores.size(), 4u);
  // The mode at 0 sigma is the mean written beside it (it was the next candidate of the
  // iteration, 0.026 from the mean on the 5 whole Run clips).
  const auto mean = lieshape::io::read_curve_csv(slurp(dir / "mean.csv"), "mean.csv", lieshape::lie::GroupKind::SO3);
  const auto zero = lieshape::io::read_curve_csv(slurp(dir / "pc1_0sigma.csv"), "pc1_0sigma.csv", lieshape::lie::GroupKind::SO3);
  ASSERT_EQ(mean.size(), zero.size());
  double worst = 0.0;
  for (int k = 0; k < mean.size(); ++k)
    for (int i = 0; i < mean.group().factors; ++i)
      worst = std::max(worst, (mean.point(k).rotation(i) - zero.point(k).rotation(i)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-12);
  // Steps that %g printed alike (1 and 1.0000001: "1") have files of their own, not one twice.
  for (const char* f : {"pc1_-2sigma.csv", "pc1_0sigma.csv", "pc2_2sigma.csv", "mean.csv", "pc1_1sigma.csv",
                        "pc1_1.0000001sigma.csv"}) {
    ASSERT_TRUE(std::filesystem::exists(dir / f)) << f;
    const auto c = lieshape::io::read_curve_csv(slurp(dir / f), f, lieshape::lie::GroupKind::SO3);
    EXPECT_EQ(c.group().factors, 21) << f;
  }
}

TEST(ShapeCli, ErrorsNameTheProblem) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const auto dir = temp_dir("errors");
  auto r = run_cli("mean --manifest " + manifest + " --label Swim --out " + (dir / "m.csv").string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no row has the label 'Swim' (labels: 'Boxing', 'Climb Stairs'"), std::string::npos) << r.out;
  r = run_cli("align --preset fancy " + manifest + " " + manifest);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("unknown preset 'fancy'"), std::string::npos) << r.out;
  // Option values out of range are option errors (exit status 2) that name the flag and the range.
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"mean --tolerance -1", "--tolerance: must be a finite number >= 0, got -1"},
           {"mean --tolerance nan", "--tolerance: must be a finite number >= 0, got nan"},
           {"mean --max-iterations -1", "--max-iterations: must be >= 0, got -1"},
           {"mean --max-iterations abc", "--max-iterations: 'abc' is not a whole number"},
           {"mean --preset fancy", "--preset: unknown preset 'fancy'"},
           {"modes --components 0", "--components: must be >= 1, got 0"},
           {"modes --components 1e999", "--components: '1e999' is not a whole number"},
           {"modes --steps 1,x", "--steps: 'x' is not a number"},
           {"modes --steps 1,2,1", "--steps: 1 is given twice"},
           {"modes --steps ''", "--steps: no values"}}) {
    r = run_cli(args + " --manifest " + manifest + " --label Walk --out " + (dir / "m").string());
    EXPECT_EQ(r.status, 2 << 8) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("lieshape: error: " + message), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "m")) << args;
  }
}

// An output folder that cannot be one (an existing file, an empty name) is refused before the
// work: before, `mean --aligned FILE` computed the mean, wrote --out and only then failed (the
// mean without its folder), `mean --aligned ''` wrote no folder in silence, and `modes --out FILE`
// failed after the whole PCA.
TEST(ShapeCli, OutputFoldersAreCheckedBeforeTheWork) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const auto dir = temp_dir("folders");
  const std::string file = (dir / "a_file.txt").string(), mean = (dir / "m.csv").string();
  std::ofstream(file) << "not a folder\n";
  const std::string base = " --manifest " + manifest + " --label 'Climb Stairs' --quiet ";
  auto r = run_cli("mean" + base + "--out " + mean + " --aligned " + file);
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  EXPECT_NE(r.out.find("lieshape: error: --aligned " + file + " is a file (expected a folder)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(mean));
  r = run_cli("mean" + base + "--out " + mean + " --aligned ''");
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  EXPECT_NE(r.out.find("--aligned is empty"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(mean));
  r = run_cli("modes --manifest " + manifest + " --label 'Climb Stairs' --out " + file + "/sub");  // with progress
  EXPECT_EQ(r.status, 1 << 8) << r.out;
  EXPECT_NE(r.out.find("--out " + file + "/sub: " + file + " is a file, not a folder"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("iteration"), std::string::npos) << "refused before the mean: " << r.out;
}

// Progress of `mean` (and `modes`, which share it) on stderr: before, nothing was printed while the
// clips were parsed nor during the medoid search (n^2 alignments), only "medoid search done" at its
// end: on three 20,000-frame recordings a minute of silence. Now the parsing is announced and the
// medoid search reports its alignments as `distances` reports pairs.
TEST(ShapeCli, MeanReportsParsingAndTheMedoidSearchAsTheyRun) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const auto dir = temp_dir("progress");
  const auto r = run_cli("mean --manifest " + manifest + " --label 'Climb Stairs' --max-iterations 0 --threads 2 --out " +
                         (dir / "mean.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::size_t parsing = r.out.find("lieshape: reading and parsing 3 clips...");
  const std::size_t built = r.out.find("lieshape: built 3 curves in ");
  const std::size_t first = r.out.find("lieshape: medoid search: 1/9 alignments (11%), ");
  const std::size_t last = r.out.find("lieshape: medoid search: 9/9 alignments (100%), ");
  EXPECT_NE(parsing, std::string::npos) << r.out;
  EXPECT_NE(built, std::string::npos) << r.out;
  EXPECT_NE(first, std::string::npos) << r.out;
  EXPECT_NE(last, std::string::npos) << r.out;
  EXPECT_LT(parsing, built) << r.out;
  EXPECT_LT(built, first) << r.out;
  EXPECT_LT(first, last) << r.out;
}

// modes on long recordings wrote its 15 mode curves (44 MB each for 20,000-frame recordings) for a
// minute after the last progress line, in silence; now it says what it writes, and where.
TEST(ShapeCli, ModesSayWhatTheyWrite) {
  if (!std::filesystem::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(manifest, "data/cmu/thesis_motions.tsv");
  const auto dir = temp_dir("modes_progress");
  const auto r = run_cli("modes --manifest " + manifest + " --label 'Climb Stairs' --max-iterations 1 --components 2 --out " +
                         (dir / "m").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto mean = lieshape::io::read_curve_csv(slurp(dir / "m" / "mean.csv"), "mean.csv", lieshape::lie::GroupKind::SO3);
  EXPECT_NE(r.out.find("lieshape modes: writing pca.tsv, scores.tsv, mean.csv, history.tsv and 10 mode curves of " +
                       std::to_string(mean.size()) + " samples to " + (dir / "m").string() + "..."),
            std::string::npos)
      << r.out;
}
