// Manifest TSV parsing: fields, paths, ranges, AMC names, and errors naming line and field.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mocap/manifest.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {
const char* const kManifest =
    "label\tamc\tasf\tstart\tend\r\n"                                  // 1
    "# a comment\r\n"                                                  // 2
    "Forward Jump\tsubjects/16/16_05.amc\tsubjects/16/16.asf\t90\t220\r\n"  // 3
    "\r\n"                                                             // 4
    "Walk\t 16_15.amc \t16.asf\t0\t130\r\n";                           // 5

std::string with_line(const std::string& extra) {
  return std::string("label\tamc\tasf\tstart\tend\n") + "Walk\ta/1.amc\ta/1.asf\t0\t10\n" + extra + "\n";
}
}  // namespace

TEST(Manifest, ParsesRowsWithLabelsContainingSpacesAndCrlf) {
  const auto rows = parse_manifest(kManifest, "m.tsv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].label, "Forward Jump");
  EXPECT_EQ(rows[0].amc, "subjects/16/16_05.amc");
  EXPECT_EQ(rows[0].asf, "subjects/16/16.asf");
  EXPECT_EQ(rows[0].range.start, 90);
  EXPECT_EQ(rows[0].range.end, 220);
  EXPECT_EQ(rows[0].range.size(), 130);
  EXPECT_EQ(rows[0].line, 3);
  EXPECT_EQ(rows[0].name(), "16_05.amc");
  EXPECT_EQ(rows[1].amc, "16_15.amc");  // trimmed
  EXPECT_EQ(rows[1].name(), "16_15.amc");
  EXPECT_EQ(rows[1].line, 5);
}

TEST(Manifest, WholeFilesAreADashInStartAndEndOrAHeaderWithoutThem) {
  // {0, 0} is study::MotionSource's "the whole file" (resolved when the clip is read).
  const auto dashed = parse_manifest("label\tamc\tasf\tstart\tend\nWalk\ta.amc\ta.asf\t-\t-\n"
                                     "Run\tb.amc\tb.asf\t5\t50\n", "m.tsv");
  ASSERT_EQ(dashed.size(), 2u);
  EXPECT_EQ(dashed[0].range.start, 0);
  EXPECT_EQ(dashed[0].range.end, 0);
  EXPECT_EQ(dashed[1].range.start, 5);
  EXPECT_EQ(dashed[1].range.end, 50);
  const auto three = parse_manifest("label\tamc\tasf\r\nWalk\ta.amc\ta.asf\r\nJump\tc.bvh\t-\r\n", "m.tsv");
  ASSERT_EQ(three.size(), 2u);
  for (const auto& r : three) {
    EXPECT_EQ(r.range.start, 0);
    EXPECT_EQ(r.range.end, 0);
  }
  EXPECT_EQ(three[1].asf, "-");
  // An empty start/end is an error whose message tells how to ask for the whole file.
  try {
    parse_manifest(with_line("Walk\tb.amc\tb.asf\t\t"), "m.tsv");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("'-' in start and end for the whole file"), std::string::npos) << e.what();
  }
}

// Several windows cut from one recording are several motions, named by their windows; the same
// window twice is refused.
TEST(Manifest, WindowsOfOneFileAreNamedByTheirWindows) {
  const auto rows = parse_manifest("label\tamc\tasf\tstart\tend\nWalk\tsubjects/14_all.amc\t14.asf\t0\t130\n"
                                   "Jump\tsubjects/14_all.amc\t14.asf\t200\t330\nRun\tb.amc\tb.asf\t5\t50\n"
                                   "All\tsubjects/14_all.amc\t14.asf\t-\t-\n", "m.tsv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].name(), "14_all.amc:0-130");
  EXPECT_EQ(rows[1].name(), "14_all.amc:200-330");
  EXPECT_EQ(rows[2].name(), "b.amc");
  EXPECT_EQ(rows[3].name(), "14_all.amc:all");
  // One file, written two ways.
  const auto dotted = parse_manifest("label\tamc\tasf\tstart\tend\nA\t./s/x.amc\tx.asf\t0\t10\nB\ts/x.amc\tx.asf\t5\t20\n", "m.tsv");
  EXPECT_EQ(dotted[1].name(), "x.amc:5-20");
  try {
    parse_manifest(with_line("Walk\ta/1.amc\ta/1.asf\t0\t10"), "m.tsv");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "start");
    EXPECT_NE(std::string(e.what()).find("the same window of 'a/1.amc' is already on line 2"), std::string::npos) << e.what();
  }
  // Different files of one name (an exporter's take.bvh in each folder) are named by their paths,
  // with their windows where one of them has several rows.
  const auto folders = parse_manifest("label\tamc\tasf\tstart\tend\nA\tx/take.bvh\t-\t-\t-\nB\ty/take.bvh\t-\t-\t-\n"
                                      "C\t./x/../y/take.bvh\t-\t0\t10\nD\tz.amc\tz.asf\t-\t-\n", "m.tsv");
  ASSERT_EQ(folders.size(), 4u);
  EXPECT_EQ(folders[0].name(), "x/take.bvh");
  EXPECT_EQ(folders[1].name(), "y/take.bvh:all");
  EXPECT_EQ(folders[2].name(), "y/take.bvh:0-10");
  EXPECT_EQ(folders[3].name(), "z.amc");
  const auto other = parse_manifest(with_line("Run\tother/1.amc\tother/1.asf\t20\t30"), "m.tsv");
  EXPECT_EQ(other[0].name(), "a/1.amc");
  EXPECT_EQ(other[1].name(), "other/1.amc");
  try {
    parse_manifest("label\tamc\tasf\tstart\tend\nA\tx,1/take.bvh\t-\t-\t-\nB\ty/take.bvh\t-\t-\t-\n", "m.tsv");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("motion name 'x,1/take.bvh' has a comma"), std::string::npos) << e.what();
  }
}

TEST(Manifest, AFileListedTwiceIsNamedWithItsFileNameAndTheAmcField) {
  // A 3-column manifest has no start column, and the path was cut before its file name
  // ('/work/shared/data/cmu/subjects/16/16_45....').
  const std::string amc = "/work/shared/data/cmu/subjects/16/16_45.amc";
  try {
    parse_manifest("label\tamc\tasf\nA\t" + amc + "\t16.asf\nB\t" + amc + "\t16.asf\n", "m.tsv");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "amc");
    EXPECT_NE(std::string(e.what()).find("the whole file '" + amc + "' is already on line 2"), std::string::npos)
        << e.what();
  }
  const std::string deep = "/a/very/long/folder/path/that/goes/on/and/on/subjects/16/16_45.amc";
  try {
    parse_manifest("label\tamc\tasf\tstart\tend\nA\t" + deep + "\t16.asf\t0\t9\nB\t" + deep + "\t16.asf\t0\t9\n", "m.tsv");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.field(), "start");
    EXPECT_NE(std::string(e.what()).find("the same window of '.../folder/path/that/goes/on/and/on/subjects/16/16_45.amc' is already on line 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(Manifest, MalformedManifestsNameLineAndField) {
  struct Case {
    const char* what;
    std::string text;
    int line;
    const char* field;
  };
  const std::vector<Case> cases = {
      {"no header", "Walk\ta.amc\ta.asf\t0\t10\n", 1, "header"},
      {"space-separated header", "label amc asf start end\n", 1, "header"},
      {"empty", "", 0, "header"},
      {"header only", "label\tamc\tasf\tstart\tend\n", 1, "row"},
      {"missing columns", with_line("Walk\tb.amc\tb.asf\t0"), 3, "end"},
      {"missing asf", with_line("Walk\tb.amc"), 3, "asf"},
      {"extra column", with_line("Walk\tb.amc\tb.asf\t0\t10\t5"), 3, "row"},
      {"empty label", with_line("\tb.amc\tb.asf\t0\t10"), 3, "label"},
      {"non-integer start", with_line("Walk\tb.amc\tb.asf\tzero\t10"), 3, "start"},
      {"fractional end", with_line("Walk\tb.amc\tb.asf\t0\t10.5"), 3, "end"},
      {"negative start", with_line("Walk\tb.amc\tb.asf\t-5\t10"), 3, "start"},
      {"start equals end", with_line("Walk\tb.amc\tb.asf\t10\t10"), 3, "end"},
      {"start after end", with_line("Walk\tb.amc\tb.asf\t20\t10"), 3, "end"},
      {"one of start/end '-'", with_line("Walk\tb.amc\tb.asf\t-\t10"), 3, "start"},
      {"end '-' alone", with_line("Walk\tb.amc\tb.asf\t0\t-"), 3, "end"},
      {"five fields under a three-column header", "label\tamc\tasf\nWalk\ta.amc\ta.asf\t0\t10\n", 2, "row"},
      {"four-column header", "label\tamc\tasf\tstart\nWalk\ta.amc\ta.asf\t0\n", 1, "header"},
      {"the same window twice", with_line("Run\ta/1.amc\ta/1.asf\t0\t10"), 3, "start"},
      // The distance CSV could not hold it: refused here, not after every pair is computed.
      {"comma in a motion name", with_line("Run\tother/a,b.amc\tother/1.asf\t0\t10"), 3, "amc"},
      {"quote in a motion name", with_line("Run\tother/a\"b.amc\tother/1.asf\t0\t10"), 3, "amc"},
  };
  for (const Case& c : cases) {
    try {
      parse_manifest(c.text, "bad.tsv");
      ADD_FAILURE() << c.what << ": no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.tsv") << c.what;
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
      EXPECT_NE(e.field().find(c.field), std::string::npos) << c.what << ": " << e.what();
    }
  }
  EXPECT_THROW(parse_manifest(with_line("Run\tb.amc\tb.asf\t0\t10"), "m.tsv", 1), ParseError);
  // An empty field says what belongs there (it said "is empty ()" for label, amc and asf).
  for (const auto& [row, message] : std::vector<std::pair<std::string, std::string>>{
           {"\tb.amc\tb.asf\t0\t10", "bad.tsv:3: label: is empty (the motion's class, e.g. Walk)"},
           {"Walk\t\tb.asf\t0\t10", "bad.tsv:3: amc: is empty (the motion file, .amc or .bvh, relative to the manifest)"},
           {"Walk\tb.amc\t\t0\t10", "bad.tsv:3: asf: is empty (the .asf skeleton of an AMC file, or '-' for a BVH file)"}}) {
    try {
      parse_manifest(with_line(row), "bad.tsv");
      ADD_FAILURE() << row << ": no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  }
}

TEST(Manifest, ReadsTheThesisManifest) {
  MOCAP_SHARED_TEXT("data/cmu/thesis_motions.tsv", text);
  const auto rows = parse_manifest(text, "thesis_motions.tsv");
  EXPECT_GT(rows.size(), 0u);
  for (const auto& r : rows) {
    EXPECT_GE(r.range.start, 0);
    EXPECT_GT(r.range.end, r.range.start);
    EXPECT_EQ(r.name().find('/'), std::string::npos);
  }
}
