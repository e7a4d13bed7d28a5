// AMC parser: values and layout against a hand-written motion, unit handling, robustness to
// bone order / CRLF / comments, typed errors naming line and field, validation against the
// skeleton, and every CMU motion in ../shared (frame counts from MANIFEST.tsv).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const char* const kAsf =
    ":units\n  length 1\n  angle deg\n"
    ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n  id 1\n  name hip\n  direction 0 -1 0\n  length 2\n  axis 0 0 0 XYZ\n"
    "  dof rx ry rz\n  end\n"
    "  begin\n  id 2\n  name knee\n  direction 0 -1 0\n  length 2\n  axis 0 0 0 XYZ\n"
    "  dof rz l\n  end\n"
    "  begin\n  id 3\n  name stub\n  direction 1 0 0\n  length 1\n  axis 0 0 0 XYZ\n  end\n"
    ":hierarchy\n  begin\n  root hip stub\n  hip knee\n  end\n";

const char* const kAmc =
    "#!OML:ASF test.asf\n"             // 1
    ":FULLY-SPECIFIED\n"               // 2
    ":DEGREES\n"                       // 3
    "1\n"                              // 4
    "root 1 2 3 10 20 30\n"            // 5
    "hip 45 0 -90\n"                   // 6
    "knee 180 0.5\n"                   // 7
    "2\n"                              // 8
    "knee 90 -0.25\n"                  // 9
    "root 4 5 6 0 0 0\n"               // 10
    "hip 1 2 3\n"                      // 11
    "3\n"                              // 12
    "hip 0 0 0\n"                      // 13
    "root 0 0 0 0 0 0\n"               // 14
    "knee 0 0\n";                      // 15

std::string replace_line(const std::string& text, int line, const std::string& replacement) {
  std::istringstream in(text);
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) out += (n == line ? replacement : l) + "\n";
  return out;
}

std::string delete_from_line(const std::string& text, int line) {
  std::istringstream in(text);
  std::string out, l;
  for (int n = 1; std::getline(in, l) && n < line; ++n) out += l + "\n";
  return out;
}

}  // namespace

TEST(AmcParser, ReadsValuesInSkeletonLayoutWithAnglesInRadians) {
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  const Motion m = parse_amc(kAmc, "test.amc", sk);
  EXPECT_TRUE(m.fully_specified);
  EXPECT_EQ(m.file_angle_unit, AngleUnit::Degrees);
  EXPECT_EQ(m.first_frame_number, 1);
  ASSERT_EQ(m.frames(), 3);
  ASSERT_EQ(m.values_per_frame(), 6 + 3 + 2);
  const int root = 0, hip = sk.bone_index("hip"), knee = sk.bone_index("knee");
  // Frame 0: translations as written, rotations converted.
  const auto r0 = m.bone_values(0, root);
  EXPECT_DOUBLE_EQ(r0[0], 1);
  EXPECT_DOUBLE_EQ(r0[2], 3);
  EXPECT_DOUBLE_EQ(r0[3], 10 * kDeg);
  EXPECT_DOUBLE_EQ(r0[5], 30 * kDeg);
  EXPECT_DOUBLE_EQ(m.bone_values(0, hip)[2], -90 * kDeg);
  EXPECT_DOUBLE_EQ(m.bone_values(0, knee)[0], 180 * kDeg);
  EXPECT_DOUBLE_EQ(m.bone_values(0, knee)[1], 0.5);  // the l dof is a length, not converted
  // Frame 1 lists bones in another order.
  EXPECT_DOUBLE_EQ(m.bone_values(1, root)[1], 5);
  EXPECT_DOUBLE_EQ(m.bone_values(1, hip)[1], 2 * kDeg);
  EXPECT_DOUBLE_EQ(m.bone_values(1, knee)[1], -0.25);
  EXPECT_EQ(m.bone_values(2, sk.bone_index("stub")).size(), 0);
  EXPECT_THROW(m.frame(3), InvalidArgument);
  EXPECT_THROW(m.frame(-1), InvalidArgument);
}

TEST(AmcParser, AngleUnitFromHeaderOrSkeleton) {
  const Skeleton deg = parse_asf(kAsf, "test.asf");
  std::string asf_rad = kAsf;
  asf_rad.replace(asf_rad.find("angle deg"), 9, "angle rad");
  const Skeleton rad = parse_asf(asf_rad, "rad.asf");
  const std::string no_flag = replace_line(kAmc, 3, "");
  const std::string radians = replace_line(kAmc, 3, ":RADIANS");
  const int hip = deg.bone_index("hip");
  EXPECT_DOUBLE_EQ(parse_amc(no_flag, "a", deg).bone_values(0, hip)[0], 45 * kDeg);
  EXPECT_DOUBLE_EQ(parse_amc(no_flag, "a", rad).bone_values(0, hip)[0], 45);
  EXPECT_DOUBLE_EQ(parse_amc(radians, "a", deg).bone_values(0, hip)[0], 45);
  EXPECT_DOUBLE_EQ(parse_amc(kAmc, "a", rad).bone_values(0, hip)[0], 45 * kDeg);
  EXPECT_EQ(parse_amc(radians, "a", deg).file_angle_unit, AngleUnit::Radians);
}

TEST(AmcParser, CrlfTabsCommentsAndBlankLinesGiveTheSameMotion) {
  std::string messy;
  for (const char* p = kAmc; *p; ++p) {
    if (*p == '\n') messy += " \t# note\r\n\t\r\n";
    else if (*p == ' ') messy += " \t ";
    else messy += *p;
  }
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  const Motion a = parse_amc(kAmc, "a.amc", sk), b = parse_amc(messy, "b.amc", sk);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.frames(), b.frames());
}

TEST(AmcParser, AcceptsAnyFirstFrameNumberAndZeroDofBoneLines) {
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  std::string text = replace_line(kAmc, 12, "102");  // bottom-up: line numbers stay valid
  text = replace_line(text, 8, "101");
  text = replace_line(text, 4, "100\nstub");
  const Motion m = parse_amc(text, "t.amc", sk);
  EXPECT_EQ(m.first_frame_number, 100);
  EXPECT_EQ(m.frames(), 3);
}

struct AmcErrorCase {
  const char* what;
  std::string text;
  int line;
  const char* field;
};

TEST(AmcParser, MalformedInputNamesLineAndField) {
  const std::string base = kAmc;
  const std::vector<AmcErrorCase> cases = {
      {"unknown bone", replace_line(base, 6, "thigh 1 2 3"), 6, "bone"},
      {"too few values", replace_line(base, 6, "hip 1 2"), 6, "hip"},
      {"too many values", replace_line(base, 7, "knee 1 2 3"), 7, "knee"},
      {"values for a bone without dofs", replace_line(base, 7, "knee 1 2\nstub 0"), 8, "stub"},
      {"non-numeric value", replace_line(base, 11, "hip 1 x 3"), 11, "hip ry"},
      {"non-finite value", replace_line(base, 11, "hip 1 1e400 3"), 11, "hip ry"},
      {"nan value", replace_line(base, 11, "hip 1 nan 3"), 11, "hip ry"},
      {"inf value", replace_line(base, 10, "root 4 5 inf 0 0 0"), 10, "root tz"},
      {"trailing garbage", replace_line(base, 10, "root 4 5 6x 0 0 0"), 10, "root tz"},
      {"missing frame number", replace_line(base, 12, "4"), 12, "frame number"},
      {"repeated frame number", replace_line(base, 8, "1"), 8, "frame number"},
      {"out-of-order frame number", replace_line(base, 12, "1"), 12, "frame number"},
      {"negative first frame", replace_line(base, 4, "-1"), 4, "frame number"},
      {"huge frame number", replace_line(base, 4, "99999999999999"), 4, "frame number"},
      {"bone data before the first frame", replace_line(base, 4, ""), 5, "frame number"},
      {"frame missing a bone", replace_line(base, 9, ""), 8, "frame 2"},
      {"last frame missing a bone (truncated)", delete_from_line(base, 15), 12, "frame 3"},
      {"bone twice in a frame", replace_line(base, 9, "hip 0 0 0"), 11, "hip"},
      {"cut off in its last line", base.substr(0, base.size() - 3), 15, "knee"},
      {"unknown header", replace_line(base, 2, ":SPEED 120"), 2, "header"},
      {"header after frames", replace_line(base, 12, ":DEGREES"), 12, "header"},
      {"both angle units", replace_line(base, 2, ":RADIANS"), 3, "header"},
      {"no frames", ":FULLY-SPECIFIED\n:DEGREES\n", 2, "frames"},
      {"empty text", "", 0, "frames"},
  };
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  for (const AmcErrorCase& c : cases) {
    try {
      parse_amc(c.text, "bad.amc", sk);
      ADD_FAILURE() << c.what << ": no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.amc") << c.what;
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
      EXPECT_NE(e.field().find(c.field), std::string::npos) << c.what << ": " << e.what();
      // Only a file that stops in a bone line is said to be cut off.
      EXPECT_EQ(std::string(e.what()).find("the file ends here, in the middle of frame 3: it looks cut off") !=
                    std::string::npos,
                c.what == std::string("cut off in its last line"))
          << c.what << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.what << ": wrong exception type: " << e.what();
    }
  }
}

TEST(AmcParser, RejectsAMotionOfAnotherSkeleton) {
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  // Same bone names but the knee has three dofs in this skeleton: the value count no longer fits.
  std::string other_asf = kAsf;
  other_asf.replace(other_asf.find("dof rz l"), 8, "dof rx ry rz");
  const Skeleton other = parse_asf(other_asf, "other.asf");
  EXPECT_THROW(parse_amc(kAmc, "test.amc", other), ParseError);
  // A skeleton with an extra moving bone: every frame lacks it.
  std::string bigger_asf = kAsf;
  bigger_asf.replace(bigger_asf.find("length 1\n  axis"), 0, "");
  bigger_asf.replace(bigger_asf.find("  end\n:hierarchy"), 0, "  end\n  begin\n  name toe\n  direction 1 0 0\n  length 1\n  dof rx\n");
  bigger_asf.replace(bigger_asf.find("hip knee"), 8, "hip knee\n  knee toe");
  const Skeleton bigger = parse_asf(bigger_asf, "bigger.asf");
  try {
    parse_amc(kAmc, "test.amc", bigger);
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("toe"), std::string::npos) << e.what();
  }
  // A parsed motion does not fit another skeleton's layout.
  const Motion m = parse_amc(kAmc, "test.amc", sk);
  EXPECT_THROW(check_motion_matches(other, m, "test"), DimensionMismatch);
  EXPECT_NO_THROW(check_motion_matches(sk, m, "test"));
}

TEST(AmcParser, CapsTheNumberOfFrames) {
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  AmcLimits limits;
  limits.max_frames = 2;
  EXPECT_THROW(parse_amc(kAmc, "t.amc", sk, limits), ParseError);
  limits.max_frames = 3;
  EXPECT_EQ(parse_amc(kAmc, "t.amc", sk, limits).frames(), 3);
}

TEST(AmcParser, ParsesEveryCmuMotionWithTheManifestFrameCount) {
  MOCAP_SHARED_TEXT("data/cmu/MANIFEST.tsv", manifest);
  std::istringstream in(manifest);
  std::string line;
  std::map<std::string, Skeleton> skeletons;
  int parsed = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, '\t')) f.push_back(cell);
    if (f.size() < 4 || f[0].size() < 4 || f[0].substr(f[0].size() - 4) != ".amc") continue;
    // The skeleton of subjects/SS/SS_TT.amc is subjects/SS/SS.asf.
    const std::string folder = f[0].substr(0, f[0].find_last_of('/') + 1);
    const std::string base = f[0].substr(folder.size());
    const std::string asf_path = folder + base.substr(0, base.find('_')) + ".asf";
    std::string amc, asf;  // MANIFEST.tsv may list files (extra/...) not present on this machine
    if (!mocap_test::read_file(mocap_test::shared_path("data/cmu/" + f[0]), amc)) continue;
    ASSERT_TRUE(mocap_test::read_file(mocap_test::shared_path("data/cmu/" + asf_path), asf)) << asf_path;
    if (!skeletons.count(asf_path)) skeletons.emplace(asf_path, parse_asf(asf, asf_path));
    const Motion m = parse_amc(amc, f[0], skeletons.at(asf_path));
    EXPECT_EQ(m.frames(), std::stoi(f[3])) << f[0];
    EXPECT_EQ(m.first_frame_number, 1) << f[0];
    for (double v : m.values) ASSERT_TRUE(std::isfinite(v)) << f[0];
    ++parsed;
  }
  EXPECT_GT(parsed, 0);
}
