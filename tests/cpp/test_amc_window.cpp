// Parsing only a frame window of an AMC file (mocap/amc_window.hpp): the same values as the
// whole-file parse, line numbers of the file in messages, range errors naming the file; and the
// study curve of a window equals the curve of the same range of the whole motion, on a real CMU
// motion.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/amc_window.hpp"
#include "mocap/asf_parser.hpp"
#include "study/motion_study.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

const char* const kAsf =
    ":units\n  length 1\n  angle deg\n"
    ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 0 0 0\n  orientation 0 0 0\n"
    ":bonedata\n"
    "  begin\n  id 1\n  name hip\n  direction 0 -1 0\n  length 2\n  axis 0 0 0 XYZ\n  dof rx ry rz\n  end\n"
    ":hierarchy\n  begin\n  root hip\n  end\n";

// Frames numbered 1..6; frame k has root translation k and hip angles (k, 2k, 3k).
std::string amc(int frames, int bad_frame = 0) {
  std::string s = "# comment\n:FULLY-SPECIFIED\n:DEGREES\n";
  for (int k = 1; k <= frames; ++k) {
    s += std::to_string(k) + "\n";
    s += "root " + std::to_string(k) + " 0 0 0 0 0\n";
    s += k == bad_frame ? "hip 1 x 3\n" : "hip " + std::to_string(k) + " " + std::to_string(2 * k) + " " + std::to_string(3 * k) + "\n";
  }
  return s;
}

}  // namespace

TEST(AmcWindow, CountsFrames) {
  EXPECT_EQ(count_amc_frames(amc(6)), 6);
  EXPECT_EQ(count_amc_frames("1 # first\r\nroot 0 0 0 0 0 0\r\n  2\t\nroot 1 2 3 4 5 6\n"), 2);
}

TEST(AmcWindow, SameValuesAsTheWholeFile) {
  const Skeleton s = parse_asf(kAsf, "t.asf");
  const std::string text = amc(6);
  const Motion whole = parse_amc(text, "t.amc", s);
  for (const FrameRange r : {FrameRange{0, 6}, FrameRange{0, 2}, FrameRange{2, 5}, FrameRange{4, 6}}) {
    const Motion w = parse_amc_frames(text, "t.amc", s, r);
    ASSERT_EQ(w.frames(), r.size());
    EXPECT_EQ(w.first_frame_number, 1 + r.start);
    EXPECT_EQ(w.fully_specified, whole.fully_specified);
    for (int f = 0; f < r.size(); ++f) EXPECT_EQ(w.frame(f), whole.frame(r.start + f));
  }
}

TEST(AmcWindow, ErrorsInsideTheWindowKeepTheFilesLineNumbers) {
  const Skeleton s = parse_asf(kAsf, "t.asf");
  const std::string text = amc(6, 4);  // frame 4's hip line is line 3 + 3*3 + 3 = 15
  try {
    parse_amc_frames(text, "t.amc", s, {2, 5});
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "t.amc");
    EXPECT_EQ(e.line(), 15);
  }
  // Outside the window the bad frame is not parsed.
  EXPECT_EQ(parse_amc_frames(text, "t.amc", s, {0, 3}).frames(), 3);
  EXPECT_EQ(parse_amc_frames(text, "t.amc", s, {4, 6}).frames(), 2);
}

TEST(AmcWindow, RangeErrorsNameTheRange) {
  const Skeleton s = parse_asf(kAsf, "t.asf");
  for (const FrameRange r : {FrameRange{0, 7}, FrameRange{-1, 3}, FrameRange{3, 3}, FrameRange{5, 6}}) {
    try {
      parse_amc_frames(amc(6), "t.amc", s, r);
      FAIL() << "no error for [" << r.start << ", " << r.end << ")";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("frames: frame range"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 6)"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_amc_frames("# nothing\n", "e.amc", s, {0, 2}), ParseError);
}

TEST(AmcWindow, StudyCurveOfAWindowOfARealMotion) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_05.amc", amc_text);
  const Skeleton s = parse_asf(asf, "16.asf");
  const Motion whole = parse_amc(amc_text, "16_05.amc", s);
  const FrameRange r{90, 220};
  const Motion w = parse_amc_frames(amc_text, "16_05.amc", s, r);
  for (const char* preset : {"default", "thesis"}) {
    for (const study::Method m : {study::Method::Dp, study::Method::LogSignature}) {
      const study::StudyOptions o = study::preset(preset, m);
      const curve::DiscreteCurve a = study::study_curve(s, whole, r, o);
      const curve::DiscreteCurve b = study::study_curve(s, w, {0, w.frames()}, o);
      ASSERT_EQ(a.size(), b.size());
      EXPECT_EQ(a.grid(), b.grid());
      for (int k = 0; k < a.size(); ++k)
        for (int f = 0; f < a.group().factors; ++f) EXPECT_EQ(a.point(k).rotation(f), b.point(k).rotation(f)) << preset;
    }
  }
}

TEST(StudyPresets, NamedAndVersioned) {
  for (const std::string& name : study::preset_names()) {
    EXPECT_GE(study::preset_version(name), 1);
    EXPECT_EQ(study::preset(name, study::Method::Dp).preset_name, name);
    EXPECT_EQ(study::preset(name, study::Method::Dp).preset_version, study::preset_version(name));
  }
  EXPECT_THROW(study::preset_version("best"), InvalidArgument);
}
