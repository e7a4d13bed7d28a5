// Manifest rows matched to the motions of a named distance matrix made from another manifest
// (mocap/manifest_matrix_rows.hpp): a row is the motion that names its file, never one that names
// another file of the same file name; undecidable rows are refused naming their line.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "mocap/manifest_matrix_rows.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

std::vector<ManifestEntry> manifest(const std::string& rows) {
  return parse_manifest("label\tamc\tasf\tstart\tend\n" + rows, "sub.tsv");
}

std::vector<std::string> names_of(const std::vector<ManifestEntry>& rows) {
  std::vector<std::string> out;
  for (const auto& r : rows) out.push_back(r.name());
  return out;
}

// The error of matching `rows` in `matrix`, or "" when they match.
std::string error_of(const std::vector<ManifestEntry>& rows, const std::vector<std::string>& matrix) {
  try {
    match_matrix_rows(rows, matrix, "sub.tsv", "D.csv");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ManifestMatrixRows, ASubsetRowIsTheMotionOfItsOwnFileNotAnotherOfItsFileName) {
  // D.csv of x/take.bvh (a run) and take.bvh (a jump): named by their paths.
  const auto full = manifest("Run\tx/take.bvh\t-\t-\t-\nJump\ttake.bvh\t-\t-\t-\nRun\t16_46.amc\t16.asf\t-\t-\n");
  const std::vector<std::string> matrix = names_of(full);
  ASSERT_EQ(matrix, (std::vector<std::string>{"x/take.bvh", "take.bvh", "16_46.amc"}));
  // Without the jump, x/take.bvh is named take.bvh in the subset: that is the jump's row in D.csv.
  const auto runs = manifest("Run\tx/take.bvh\t-\t-\t-\nRun\tsubjects/16/16_46.amc\t16.asf\t-\t-\n");
  ASSERT_EQ(runs[0].name(), "take.bvh");
  EXPECT_EQ(match_matrix_rows(runs, matrix, "sub.tsv", "D.csv"), (std::vector<size_t>{0, 2}));
  // The file without a folder is the one D.csv calls take.bvh.
  EXPECT_EQ(match_matrix_rows(manifest("Jump\t./take.bvh\t-\t-\t-\n"), matrix, "sub.tsv", "D.csv"),
            (std::vector<size_t>{1}));
  // A third file of that name is neither, and the message names the line and D.csv's candidates.
  const std::string e = error_of(manifest("Run\tz/take.bvh\t-\t-\t-\n"), matrix);
  EXPECT_NE(e.find("sub.tsv:2: amc: D.csv has no motion named 'take.bvh' for 'z/take.bvh'; its motions of that "
                   "file name are 'x/take.bvh', 'take.bvh'"),
            std::string::npos)
      << e;
}

TEST(ManifestMatrixRows, AFileNameAloneInTheMatrixIsAnyFileOfThatName) {
  // D.csv from a manifest with one take.bvh (in some folder): a subset's row of it, wherever
  // its folder, is that motion.
  const std::vector<std::string> matrix{"take.bvh", "b.amc"};
  EXPECT_EQ(match_matrix_rows(manifest("A\tother/take.bvh\t-\t-\t-\nB\tb.amc\tb.asf\t0\t5\n"), matrix, "sub.tsv", "D.csv"),
            (std::vector<size_t>{0, 1}));
  // Two files of that name in the subset cannot both be it.
  const std::string e = error_of(manifest("A\tp/take.bvh\t-\t-\t-\nB\tq/take.bvh\t-\t-\t-\n"), matrix);
  EXPECT_NE(e.find("sub.tsv:3: amc: 'q/take.bvh' is the motion 'take.bvh' of D.csv, which line 2 already is"),
            std::string::npos)
      << e;
}

TEST(ManifestMatrixRows, WindowsMatchTheirOwnWindow) {
  const auto full = manifest("W\ts/14_all.amc\t14.asf\t0\t130\nW\ts/14_all.amc\t14.asf\t200\t330\n"
                             "A\tx/take.bvh\t-\t-\t-\nB\ty/take.bvh\t-\t-\t-\nB\ty/take.bvh\t-\t0\t10\n");
  const std::vector<std::string> matrix = names_of(full);
  ASSERT_EQ(matrix, (std::vector<std::string>{"14_all.amc:0-130", "14_all.amc:200-330", "x/take.bvh",
                                              "y/take.bvh:all", "y/take.bvh:0-10"}));
  // Alone in the subset, each is named by its file name only, which D.csv does not have.
  const auto sub = manifest("W\t14_all.amc\t14.asf\t200\t330\nB\t./y/take.bvh\t-\t0\t10\nB\ty/take.bvh\t-\t-\t-\n");
  EXPECT_EQ(match_matrix_rows(sub, matrix, "sub.tsv", "D.csv"), (std::vector<size_t>{1, 4, 3}));
  const std::string e = error_of(manifest("W\t14_all.amc\t14.asf\t0\t100\n"), matrix);
  EXPECT_NE(e.find("sub.tsv:2: amc: D.csv has no motion named '14_all.amc' for '14_all.amc' frames 0-100; its "
                   "motions of that file name are '14_all.amc:0-130', '14_all.amc:200-330'"),
            std::string::npos)
      << e;
}

TEST(ManifestMatrixRows, ARowThatCouldBeSeveralMotionsIsRefused) {
  // A hand-made D.csv with the whole file and a window of it: a row of that window is either.
  const std::string e = error_of(manifest("A\ta.amc\ta.asf\t0\t10\n"), {"a.amc", "a.amc:0-10"});
  EXPECT_NE(e.find("sub.tsv:2: amc: 'a.amc' frames 0-10 could be any of the motions 'a.amc', 'a.amc:0-10' of D.csv"),
            std::string::npos)
      << e;
}

TEST(ManifestMatrixRows, AManifestMatchesItsOwnMatrixRowForRow) {
  const auto rows = manifest("A\tx/take.bvh\t-\t-\t-\nB\ttake.bvh\t-\t-\t-\nC\ts/14_all.amc\t14.asf\t0\t130\n"
                             "C\ts/14_all.amc\t14.asf\t200\t330\nD\tsubjects/16/16_05.amc\t16.asf\t90\t220\n"
                             "E\tdir:1/a.bvh\t-\t-\t-\n");
  std::vector<std::string> matrix = names_of(rows);
  EXPECT_EQ(match_matrix_rows(rows, matrix, "sub.tsv", "D.csv"), (std::vector<size_t>{0, 1, 2, 3, 4, 5}));
  // In any order of the matrix.
  std::reverse(matrix.begin(), matrix.end());
  EXPECT_EQ(match_matrix_rows(rows, matrix, "sub.tsv", "D.csv"), (std::vector<size_t>{5, 4, 3, 2, 1, 0}));
}
