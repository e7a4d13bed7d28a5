// `lieshape evaluate` end to end on a tiny manifest (8 short windows of 4 CMU subjects, 3
// candidates; a few seconds): the report has every candidate's row, the choices and the nested
// table; bad input gets a clear error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using lieshape::testutil::run_cli;

namespace {

fs::path write_manifest(const std::string& name, const std::string& rows) {
  const fs::path dir = fs::temp_directory_path() / ("lieshape_evaluate_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path cmu = fs::relative(fs::path(LIESHAPE_SHARED_DIR) / "data/cmu", dir);
  std::ofstream out(dir / name);
  out << "label\tamc\tasf\tstart\tend\n";
  std::string r = rows;
  for (size_t p; (p = r.find("CMU/")) != std::string::npos;) r.replace(p, 4, cmu.string() + "/");
  out << r;
  return dir / name;
}

}  // namespace

TEST(EvaluateCli, TinyManifestReport) {
  LIESHAPE_SHARED_FILE(asf, "data/cmu/subjects/16/16.asf");
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  const fs::path m = write_manifest("tiny.tsv",
                                    "Walk\tCMU/subjects/16/16_16.amc\tCMU/subjects/16/16.asf\t0\t40\n"
                                    "Run\tCMU/subjects/16/16_45.amc\tCMU/subjects/16/16.asf\t0\t40\n"
                                    "Jump\tCMU/subjects/16/16_05.amc\tCMU/subjects/16/16.asf\t120\t160\n"
                                    "Walk\tCMU/subjects/35/35_12.amc\tCMU/subjects/35/35.asf\t0\t40\n"
                                    "Run\tCMU/subjects/35/35_26.amc\tCMU/subjects/35/35.asf\t0\t40\n"
                                    "Jump\tCMU/subjects/13/13_11.amc\tCMU/subjects/13/13.asf\t220\t260\n"
                                    "Jump\tCMU/subjects/13/13_13.amc\tCMU/subjects/13/13.asf\t190\t230\n"
                                    "Run\tCMU/subjects/02/02_03.amc\tCMU/subjects/02/02.asf\t0\t40\n");
  const auto r = run_cli("evaluate --manifest " + m.string() +
                         " --candidates dp:default,dp:default+heading,logsig:default --pca 2 --threads 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("8 clips of 4 subjects (16, 35, 13, 02)"), std::string::npos) << r.out;
  for (const char* row : {"| dp:default |", "| dp:default+heading |", "| logsig:default |", "Nested selection",
                          "Chosen by the protocol", "| 02 | 1 |"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
}

TEST(EvaluateCli, BadInputGetsClearErrors) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(asf, "data/cmu/subjects/16/16.asf");
  const fs::path m = write_manifest("one.tsv", "Walk\tCMU/subjects/16/16_16.amc\tCMU/subjects/16/16.asf\t0\t40\n"
                                               "Run\tCMU/subjects/16/16_45.amc\tCMU/subjects/16/16.asf\t0\t40\n");
  // An unknown or empty candidate list is an option error (exit 2), found before the manifest is read.
  auto r = run_cli("evaluate --manifest /nonexistent/m.tsv --candidates dp:nonsense");
  EXPECT_EQ(r.status, 2 << 8) << r.out;
  EXPECT_NE(r.out.find("lieshape: error: --candidates: unknown candidate or group 'dp:nonsense'"), std::string::npos) << r.out;
  r = run_cli("evaluate --manifest /nonexistent/m.tsv --candidates ''");
  EXPECT_EQ(r.status, 2 << 8) << r.out;
  EXPECT_NE(r.out.find("lieshape: error: --candidates: empty list"), std::string::npos) << r.out;
  r = run_cli("evaluate --manifest " + m.string() + " --candidates logsig:default --quiet");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("at least two subjects"), std::string::npos) << r.out;
}

namespace {
std::vector<std::vector<double>> csv_values(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, line);  // header
  while (std::getline(ss, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    std::string cell;
    std::getline(ls, cell, ',');  // name
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

TEST(EvaluateCli, DistancesMirrorTakesTheNearerOfEachPairAndItsMirror) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(asf, "data/cmu/subjects/16/16.asf");
  const fs::path m = write_manifest("mirror.tsv", "Walk\tCMU/subjects/16/16_16.amc\tCMU/subjects/16/16.asf\t0\t120\n"
                                                  "Walk\tCMU/subjects/35/35_12.amc\tCMU/subjects/35/35.asf\t0\t120\n"
                                                  "Run\tCMU/subjects/16/16_45.amc\tCMU/subjects/16/16.asf\t0\t100\n"
                                                  "Run\tCMU/subjects/35/35_26.amc\tCMU/subjects/35/35.asf\t0\t100\n");
  const auto plain = run_cli("distances --manifest " + m.string() + " --quiet --out -");
  const auto mirror = run_cli("distances --manifest " + m.string() + " --quiet --mirror --out -");
  ASSERT_EQ(plain.status, 0) << plain.out;
  ASSERT_EQ(mirror.status, 0) << mirror.out;
  const auto a = csv_values(plain.out), b = csv_values(mirror.out);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  int smaller = 0;
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j) {
      EXPECT_LE(b[i][j], a[i][j] * (1 + 1e-15)) << i << "," << j;
      EXPECT_EQ(b[i][j], b[j][i]);
      smaller += b[i][j] < a[i][j] * (1 - 1e-6);
    }
  // Some pairs are nearer to the other's mirror (measured: 8 of the 12 off-diagonal entries).
  EXPECT_GT(smaller, 0);
}

// The default preset (version 3): the log-signature is mirror invariant and time augmented,
// `--no-mirror` / `--no-time` turn them off, `--mirror --time` spell the same as the preset.
TEST(EvaluateCli, DefaultLogSignatureIsMirrorInvariantWithTimeAndBothCanBeTurnedOff) {
  if (!fs::exists(LIESHAPE_CLI_PATH)) GTEST_SKIP() << "CLI not built: " << LIESHAPE_CLI_PATH;
  LIESHAPE_SHARED_FILE(asf, "data/cmu/subjects/16/16.asf");
  const fs::path m = write_manifest("mirror-logsig.tsv", "Walk\tCMU/subjects/16/16_16.amc\tCMU/subjects/16/16.asf\t0\t120\n"
                                                         "Walk\tCMU/subjects/35/35_12.amc\tCMU/subjects/35/35.asf\t0\t120\n"
                                                         "Run\tCMU/subjects/16/16_45.amc\tCMU/subjects/16/16.asf\t0\t100\n");
  const std::string base = "distances --method logsig --manifest " + m.string() + " --quiet --out -";
  const auto preset = run_cli(base), spelled = run_cli(base + " --mirror --time"),
             no_mirror = run_cli(base + " --no-mirror"), neither = run_cli(base + " --no-mirror --no-time");
  for (const auto* r : {&preset, &spelled, &no_mirror, &neither}) ASSERT_EQ(r->status, 0) << r->out;
  EXPECT_EQ(preset.out, spelled.out);
  const auto a = csv_values(preset.out), b = csv_values(no_mirror.out), c = csv_values(neither.out);
  int smaller = 0, timed = 0;
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) {
      if (i == j) continue;
      EXPECT_LE(a[i][j], b[i][j] * (1 + 1e-12)) << i << "," << j;  // the min over the mirror
      smaller += a[i][j] < b[i][j] * (1 - 1e-6);
      timed += std::abs(b[i][j] - c[i][j]) > 1e-6 * c[i][j];
    }
  EXPECT_GT(smaller, 0);
  EXPECT_EQ(timed, 6) << "time augmentation should change every distance";
}
