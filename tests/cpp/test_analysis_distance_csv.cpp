// The named distance-matrix CSV format (analysis/distance_csv.hpp): parsing, exact round trip,
// restriction, and one clear ParseError per kind of malformed input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/distance_csv.hpp"
#include "analysis/distance_matrix.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

using namespace lieshape;
using namespace lieshape::analysis;

namespace {

const char* kGood =
    "motion,a.amc,b.amc,c.amc\n"
    "a.amc,0.0,1.5,2.25\n"
    "b.amc,1.5,0,3e-1\n"
    "c.amc,2.25,0.3,0.0\n";

// The ParseError message for `text`, or "no error".
std::string error_of(const std::string& text) {
  try {
    parse_distance_csv(text, "D.csv");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(DistanceCsv, ParsesNamesAndValues) {
  const NamedDistanceMatrix m = parse_distance_csv(kGood, "D.csv");
  EXPECT_EQ(m.names, (std::vector<std::string>{"a.amc", "b.amc", "c.amc"}));
  ASSERT_EQ(m.values.rows(), 3);
  EXPECT_EQ(m.values(0, 2), 2.25);
  EXPECT_EQ(m.values(1, 2), 0.3);
  EXPECT_EQ(m.values(2, 1), 0.3);
}

TEST(DistanceCsv, AcceptsCrlfBlankLinesAndSpaces) {
  const std::string text =
      "motion, a.amc ,b.amc\r\n\r\n a.amc ,0, 1.25\r\nb.amc,\t1.25 ,0\r\n\n";
  const NamedDistanceMatrix m = parse_distance_csv(text, "D.csv");
  EXPECT_EQ(m.names, (std::vector<std::string>{"a.amc", "b.amc"}));
  EXPECT_EQ(m.values(0, 1), 1.25);
}

TEST(DistanceCsv, WriteThenParseIsExact) {
  NamedDistanceMatrix m;
  m.names = {"x", "y", "z"};
  m.values.resize(3, 3);
  const double v1 = 1.0 / 3.0, v2 = std::sqrt(2.0) * 1e-7, v3 = 123456.789012345678;
  m.values << 0, v1, v2, v1, 0, v3, v2, v3, 0;
  const NamedDistanceMatrix back = parse_distance_csv(write_distance_csv(m), "roundtrip");
  EXPECT_EQ(back.names, m.names);
  EXPECT_EQ(back.values, m.values);
  EXPECT_EQ(write_distance_csv(m).substr(0, 13), "motion,x,y,z\n");
}

TEST(DistanceCsv, RestrictPicksAndReorders) {
  const NamedDistanceMatrix m = parse_distance_csv(kGood, "D.csv");
  const NamedDistanceMatrix r = restrict_distance_matrix(m, {"c.amc", "a.amc"});
  EXPECT_EQ(r.names, (std::vector<std::string>{"c.amc", "a.amc"}));
  EXPECT_EQ(r.values(0, 1), 2.25);
  EXPECT_EQ(r.values(0, 0), 0.0);
  EXPECT_THROW(restrict_distance_matrix(m, {"a.amc", "nope.amc"}), InvalidArgument);
  EXPECT_THROW(restrict_distance_matrix(m, {"a.amc", "a.amc"}), InvalidArgument);
}

TEST(DistanceCsv, MalformedInputNamesLineAndField) {
  EXPECT_EQ(error_of(""), "D.csv: empty distance matrix file (no header)");
  EXPECT_NE(error_of("name,a,b\na,0,1\nb,1,0\n").find("D.csv:1: column 1: header must start with 'motion'"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,a\na,0,1\na,1,0\n").find("D.csv:1: column 3: motion name 'a' repeats"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\nb,0,1\na,1,0\n").find("D.csv:2: column 1: row name 'b' should be 'a'"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,1\nb,1,0,5\n").find("D.csv:3: row has 4 fields, expected 3"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,x1\nb,1,0\n").find("D.csv:2: column 3 (b): 'x1' is not a number"),
            std::string::npos) << error_of("motion,a,b\na,0,x1\nb,1,0\n");
  EXPECT_NE(error_of("motion,a,b\na,0,\nb,1,0\n").find("D.csv:2: column 3 (b): '' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,nan\nb,nan,0\n").find("D.csv:2: column 3 (b): 'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,inf\nb,inf,0\n").find("not finite"), std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,-1\nb,-1,0\n").find("negative distance"), std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0.5,1\nb,1,0\n").find("D.csv:2: column 2 (a): diagonal entry"),
            std::string::npos);
  EXPECT_NE(error_of("motion,a,b\na,0,1\nb,1.1,0\n").find("D.csv:3: column 2 (a): matrix is not symmetric"),
            std::string::npos) << error_of("motion,a,b\na,0,1\nb,1.1,0\n");
  // Symmetry is relative: a matrix of small distances is held to the same standard (8x apart at
  // 1e-10 is no rounding), and rounding at the matrix's scale passes (1e-17 vs 0 beside a 1).
  EXPECT_NE(error_of("motion,a,b\na,0,8e-10\nb,1e-10,0\n").find("matrix is not symmetric: (a, b) vs (b, a): 8.0000000000000003e-10 vs 1e-10"),
            std::string::npos) << error_of("motion,a,b\na,0,8e-10\nb,1e-10,0\n");
  EXPECT_NO_THROW(parse_distance_csv("motion,a,b,c\na,0,1e-17,1\nb,0,0,1\nc,1,1,0\n", "D.csv"));
  EXPECT_NO_THROW(parse_distance_csv("motion,a,b\na,0,1.0000000000000002e-10\nb,1e-10,0\n", "D.csv"));
  EXPECT_THROW(validate_distance_matrix((RowMatrix(2, 2) << 0, 8e-10, 1e-10, 0).finished(), "D"), InvalidArgument);
  EXPECT_NO_THROW(validate_distance_matrix((RowMatrix(2, 2) << 0, 1e-300, 1e-300 * (1 + 1e-15), 0).finished(), "D"));
  EXPECT_NE(error_of("motion,a,b,c\na,0,1,1\nb,1,0,1\n").find("only 2 rows for 3 motions"), std::string::npos);
  EXPECT_NE(error_of("motion,a\na,0\na,0\n").find("D.csv:3: more rows than the 1 header names"),
            std::string::npos);
  EXPECT_NE(error_of("motion\n").find("header names no motions"), std::string::npos);
  EXPECT_NE(error_of("motion,a,,b\n").find("column 3: empty motion name"), std::string::npos);
}

TEST(DistanceCsv, WriterRejectsMismatchAndBadNames) {
  NamedDistanceMatrix m;
  m.names = {"a", "b"};
  m.values = RowMatrix::Zero(3, 3);
  EXPECT_THROW(write_distance_csv(m), DimensionMismatch);
  m.values = RowMatrix::Zero(2, 2);
  m.names = {"a", "b,c"};
  EXPECT_THROW(write_distance_csv(m), InvalidArgument);
}

TEST(DistanceCsv, ReadsEveryThesisReferenceMatrix) {
  for (const char* f : {"dp_depth1.csv", "dp_depth4.csv", "dp_depth10.csv", "logsig_level1.csv",
                        "logsig_level2.csv", "logsig_level3.csv"}) {
    LIESHAPE_SHARED_FILE(path, std::string("reference/thesis/") + f);
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const NamedDistanceMatrix m = parse_distance_csv(ss.str(), path);
    EXPECT_EQ(m.values.rows(), 44) << f;  // Table B.1: 44 motions
    EXPECT_EQ(m.names.front(), "16_05.amc");
    EXPECT_EQ(parse_distance_csv(write_distance_csv(m), "again").values, m.values);
  }
}
