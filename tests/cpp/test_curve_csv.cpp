// The curve CSV format (io/curve_csv.hpp) and the strict numeric CSV reader behind it.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/curve_csv.hpp"
#include "lie/so3.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {
std::string parse_error(const std::string& text, lie::GroupKind kind = lie::GroupKind::SO3) {
  try {
    io::read_curve_csv(text, "c.csv", kind);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
const std::string kIdentityRow = ",1,0,0,0,1,0,0,0,1";
}  // namespace

TEST(CurveCsv, RoundTripsExactly) {
  std::mt19937_64 rng(61);
  for (lie::GroupKind kind : {lie::GroupKind::SO3, lie::GroupKind::SE3}) {
    const lie::ProductGroup g{kind, 3};
    const Eigen::VectorXd grid = testutil::random_grid(rng, 12);
    const curve::DiscreteCurve c = testutil::random_curve(rng, g, 12, &grid);
    const curve::DiscreteCurve back = io::read_curve_csv(io::write_curve_csv(c), "x", kind);
    ASSERT_EQ(back.group(), g);
    ASSERT_EQ(back.size(), c.size());
    EXPECT_EQ(back.grid(), c.grid());
    for (int k = 0; k < c.size(); ++k)
      for (int f = 0; f < 3; ++f) {
        EXPECT_EQ(back.point(k).rotation(f), c.point(k).rotation(f));
        EXPECT_EQ(back.point(k).translation(f), c.point(k).translation(f));
      }
  }
}

// The group a file's first line names is the default (a written SE(3) curve reads back without
// being told), a front end's group that contradicts it is an error naming the file, and a file
// without that line is SO(3) unless told.
TEST(CurveCsv, TheFirstLineNamesTheGroup) {
  std::mt19937_64 rng(62);
  const curve::DiscreteCurve se3 = testutil::random_curve(rng, lie::ProductGroup{lie::GroupKind::SE3, 2}, 5);
  const std::string text = io::write_curve_csv(se3);
  EXPECT_EQ(io::curve_csv_group(text), lie::GroupKind::SE3);
  EXPECT_EQ(io::curve_csv_group("\xEF\xBB\xBF" + text), lie::GroupKind::SE3);  // after a BOM too
  EXPECT_EQ(io::curve_csv_kind(text, "c.csv", std::nullopt), lie::GroupKind::SE3);
  EXPECT_EQ(io::read_curve_csv(text, "c.csv", io::curve_csv_kind(text, "c.csv", std::nullopt)).group(), se3.group());
  try {
    io::curve_csv_kind(text, "c.csv", lie::GroupKind::SO3);
    ADD_FAILURE() << "a contradicting group was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("c.csv: its first line says it is a curve in SE(3), but it was to be read as one in SO(3)"), std::string::npos) << e.what();
  }
  const std::string bare = text.substr(text.find('\n') + 1);
  EXPECT_EQ(io::curve_csv_group(bare), std::nullopt);
  EXPECT_EQ(io::curve_csv_kind(bare, "c.csv", std::nullopt), lie::GroupKind::SO3);
  EXPECT_EQ(io::curve_csv_kind(bare, "c.csv", lie::GroupKind::SE3), lie::GroupKind::SE3);
}

TEST(CurveCsv, AcceptsHeaderCommentsCrlfAndMapsGridToUnitInterval) {
  const std::string text = "# a comment\r\ns,r00,r01,r02,r10,r11,r12,r20,r21,r22\r\n\r\n10" + kIdentityRow +
                           "\r\n12" + kIdentityRow + "\r\n20" + kIdentityRow + "\r\n";
  const curve::DiscreteCurve c = io::read_curve_csv(text, "c.csv", lie::GroupKind::SO3);
  EXPECT_EQ(c.size(), 3);
  EXPECT_DOUBLE_EQ(c.grid()[1], 0.2);
  EXPECT_EQ(c.grid()[2], 1.0);
}

TEST(CurveCsv, ErrorsNameLineAndColumn) {
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n1,1,0,0,0,1,0,0,0\n").find("c.csv:2: row: has 9 fields (expected 10 like the first data row)"),
            std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n1,1,0,x,0,1,0,0,0,1\n").find("c.csv:2: column 4: 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n1,1,0,nan,0,1,0,0,0,1\n").find("c.csv:2: column 4: 'nan' is not finite (expected a finite number)"),
            std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n0" + kIdentityRow + "\n").find("c.csv:2: column 1: s = 0 after s = 0 on line 1 (expected s strictly increasing)"),
            std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n").find("(expected at least 2 for a curve)"), std::string::npos);
  EXPECT_NE(parse_error("").find("(expected at least 2 for a curve)"), std::string::npos);
  EXPECT_NE(parse_error("0,1,2\n1,2,3\n").find("row: has 3 columns (expected s and then 9 per SO(3) factor: 10, 19, ... columns; is --group right?)"), std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n1,2,0,0,0,1,0,0,0,1\n").find("c.csv:2: sample 1: factor 0: rotation is not orthogonal"),
            std::string::npos);
  EXPECT_NE(parse_error("0" + kIdentityRow + "\n1" + kIdentityRow + "\n", lie::GroupKind::SE3).find("SE(3)"),
            std::string::npos);
  // 37 columns are SO(3)^4 or SE(3)^3: an SE(3)^3 curve without its first line, read as SO(3), fails
  // on a "rotation" made of translations, and the message says the group may be the mistake.
  std::string se3_row;
  for (int f = 0; f < 3; ++f) se3_row += kIdentityRow + ",1.5,2,3";
  const std::string se3 = "0" + se3_row + "\n1" + se3_row + "\n";
  EXPECT_NE(parse_error(se3).find("c.csv:1: sample 0: factor 1: rotation is not orthogonal"), std::string::npos);
  EXPECT_NE(parse_error(se3).find("; its 37 columns also fit SE(3)^3: is --group right?)"), std::string::npos) << parse_error(se3);
  EXPECT_NO_THROW(io::read_curve_csv(se3, "c.csv", lie::GroupKind::SE3));
  EXPECT_EQ(parse_error("0" + kIdentityRow + "\n1,2,0,0,0,1,0,0,0,1\n").find("is --group right"), std::string::npos);  // 10 columns fit SO(3) only
}

TEST(NumericCsv, SeparatorsAndLimits) {
  const io::NumericTable t = io::read_numeric_csv("1 2  3\n4\t5\t6\n", "t");
  ASSERT_EQ(t.values.rows(), 2);
  EXPECT_EQ(t.values(1, 2), 6.0);
  EXPECT_EQ(t.source_lines[1], 2);
  EXPECT_THROW(io::read_numeric_csv("1,2\n3,4\n5,6\n", "t", 4), ParseError);
  EXPECT_THROW(io::read_numeric_csv("1,2\n3,1e999\n", "t"), ParseError);
}

TEST(CurveCsv, SixSignificantDigitsAreAcceptedAndProjectedOntoSO3) {
  std::mt19937_64 rng(7);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const curve::DiscreteCurve c = testutil::random_curve(rng, g, 20);
  std::string text;
  char buf[32];
  for (int k = 0; k < c.size(); ++k) {
    text += std::to_string(k);
    for (int f = 0; f < 2; ++f)
      for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) {
          std::snprintf(buf, sizeof buf, ",%.6g", c.point(k).rotation(f)(r, col));
          text += buf;
        }
    text += "\n";
  }
  const curve::DiscreteCurve back = io::read_curve_csv(text, "six.csv", lie::GroupKind::SO3);
  for (int k = 0; k < c.size(); ++k)
    for (int f = 0; f < 2; ++f) {
      const Eigen::Matrix3d& R = back.point(k).rotation(f);
      EXPECT_LT(lie::orthogonality_error(R), 1e-14);           // re-projected onto SO(3)
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
      EXPECT_LT((R - c.point(k).rotation(f)).norm(), 5e-6);   // and close to the unrounded one
    }
  // Four significant digits are too coarse: rejected with the tolerance in the message.
  std::string coarse = "0" + kIdentityRow + "\n1,0.9801,-0.1987,0,0.1987,0.9801,0,0,0,1.003\n";
  EXPECT_NE(parse_error(coarse).find("c.csv:2: sample 1: factor 0: rotation is not orthogonal"), std::string::npos)
      << parse_error(coarse);
  EXPECT_NE(parse_error(coarse).find("at least 5 significant digits"), std::string::npos);
}

TEST(CurveCsv, GridWhoseRangeOverflowsIsRescaledCorrectly) {
  const curve::DiscreteCurve c = io::read_curve_csv(
      "-1e308" + kIdentityRow + "\n0" + kIdentityRow + "\n1e308" + kIdentityRow + "\n", "c.csv", lie::GroupKind::SO3);
  EXPECT_EQ(c.grid()[0], 0.0);
  EXPECT_DOUBLE_EQ(c.grid()[1], 0.5);
  EXPECT_EQ(c.grid()[2], 1.0);
  // Steps too small for the range to survive rescaling: an error that says so, never "0 then 0".
  const std::string e = parse_error("0" + kIdentityRow + "\n1e-300" + kIdentityRow + "\n1e300" + kIdentityRow + "\n");
  EXPECT_NE(e.find("c.csv:2: column 1: s = 1e-300 is too close to s = 0"), std::string::npos) << e;
}
