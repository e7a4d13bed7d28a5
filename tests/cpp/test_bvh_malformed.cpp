// Malformed BVH inputs: each gives a ParseError naming the file, the line and the field, in words
// a user understands (never a crash, a silent truncation or a huge allocation).
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "mocap/bvh_parser.hpp"

namespace {

using namespace lieshape;

const std::string kHead =
    "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    " JOINT Spine\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n";
const std::string kMotion = "MOTION\nFrames: 2\nFrame Time: 0.008333\n0 0 0 0 0 0 0 0 0\n1 2 3 4 5 6 7 8 9\n";

struct Case {
  const char* name;
  std::string text;
  int line;
  const char* field;    // substring of ParseError::field()
  const char* message;  // substring of what()
};

std::string replaced(const std::string& s, const std::string& a, const std::string& b) {
  std::string out = s;
  const size_t p = out.find(a);
  if (p == std::string::npos) ADD_FAILURE() << "test text lacks " << a;
  else out.replace(p, a.size(), b);
  return out;
}

const std::string kGood = kHead + kMotion;

class BvhMalformed : public ::testing::TestWithParam<Case> {};

TEST(BvhMalformedBaseline, TheUnmodifiedTextParses) { EXPECT_NO_THROW(mocap::parse_bvh(kGood, "good.bvh")); }

// Unwrapped angles of a long recording (a joint turned 2,000 times) are angles, read as written;
// the limit (kMaxFileAngleDegrees, 1e9) is far above them.
TEST(BvhMalformedBaseline, UnwrappedAnglesAreRead) {
  const mocap::BvhClip c = mocap::parse_bvh(replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 720008 -1e9"), "good.bvh");
  EXPECT_EQ(c.values[16], 720008.0);
  EXPECT_EQ(c.values[17], -1e9);
}

TEST_P(BvhMalformed, NamesFileLineAndField) {
  const Case& c = GetParam();
  try {
    mocap::parse_bvh(c.text, "bad.bvh");
    FAIL() << c.name << ": no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.bvh") << c.name;
    EXPECT_EQ(e.line(), c.line) << c.name << ": " << e.what();
    EXPECT_NE(e.field().find(c.field), std::string::npos) << c.name << ": field '" << e.field() << "' " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
  }
}

mocap::BvhLimits small_limits() {
  mocap::BvhLimits l;
  l.max_frames = 10;
  return l;
}

TEST(BvhMalformedLimits, FrameCountBeyondTheLimitFailsBeforeAllocating) {
  const std::string t = replaced(kGood, "Frames: 2", "Frames: 11");
  try {
    mocap::parse_bvh(t, "big.bvh", small_limits());
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(std::string(e.what()).find("exceeds the limit"), std::string::npos) << e.what();
  }
  // A count the text cannot hold is refused before the values are reserved.
  EXPECT_THROW(mocap::parse_bvh(replaced(kGood, "Frames: 2", "Frames: 1000000"), "x.bvh"), ParseError);
}

TEST(BvhMalformedLimits, DeepHierarchyIsRefused) {
  std::string t = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n";
  for (int i = 0; i < 600; ++i) t += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  mocap::BvhLimits l;
  l.max_depth = 500;
  EXPECT_THROW(mocap::parse_bvh(t, "deep.bvh", l), ParseError);
}

INSTANTIATE_TEST_SUITE_P(
    Table, BvhMalformed,
    ::testing::Values(
        Case{"empty", "", 0, "HIERARCHY", "empty"},
        Case{"no HIERARCHY", "ROOT Hips\n", 1, "HIERARCHY", "starts with"},
        Case{"no ROOT", "HIERARCHY\nJOINT x\n", 2, "ROOT", "expected 'ROOT name'"},
        Case{"root without name", replaced(kGood, "ROOT Hips", "ROOT"), 2, "ROOT", "missing joint name"},
        Case{"missing brace", replaced(kGood, "ROOT Hips\n{", "ROOT Hips\nOFFSET"), 3, "ROOT Hips", "expected '{'"},
        Case{"offset with 2 numbers", replaced(kGood, "OFFSET 0 1 0\n  CHANNELS", "OFFSET 0 1\n  CHANNELS"), 8, "Spine OFFSET", "expected 3 numbers"},
        Case{"offset not a number", replaced(kGood, "OFFSET 0 0 0", "OFFSET 0 zero 0"), 4, "Hips OFFSET", "'zero' is not a number"},
        Case{"channel count mismatch", replaced(kGood, "CHANNELS 3 Zrotation", "CHANNELS 2 Zrotation"), 9, "Spine CHANNELS", "says 2 channels but lists 3"},
        Case{"channel count too big", replaced(kGood, "CHANNELS 3 Zrotation", "CHANNELS 7 Zrotation"), 9, "Spine CHANNELS", "0..6"},
        Case{"unknown channel", replaced(kGood, "Zrotation Xrotation Yrotation\n  End", "Zrotation Xrotation Wrotation\n  End"), 9, "Spine CHANNELS", "'Wrotation' is not a channel"},
        Case{"repeated channel", replaced(kGood, "Zrotation Xrotation Yrotation\n  End", "Zrotation Xrotation Zrotation\n  End"), 9, "Spine CHANNELS", "listed twice"},
        Case{"duplicate joint name", replaced(kGood, "JOINT Spine", "JOINT Hips"), 6, "JOINT", "already used on line 2"},
        Case{"unknown keyword", replaced(kGood, "  End Site", "  Endsite"), 10, "Spine", "got 'Endsite'"},
        Case{"garbage in block", replaced(kGood, "  End Site", "  Bogus"), 10, "Spine", "expected OFFSET, CHANNELS"},
        Case{"missing closing brace", replaced(kGood, "  }\n }\n}\n", "  }\n }\n"), 15, "Hips", "MOTION inside the block"},
        Case{"no MOTION", kHead, 15, "MOTION", "expected 'MOTION'"},
        Case{"two roots", kHead + "ROOT Other\n", 16, "ROOT", "several ROOTs"},
        Case{"no Frames", replaced(kGood, "Frames: 2", "Framez 2"), 17, "Frames", "expected 'Frames: N'"},
        Case{"zero frames", replaced(kGood, "Frames: 2", "Frames: 0"), 17, "Frames", ">= 1"},
        Case{"bad frame time", replaced(kGood, "Frame Time: 0.008333", "Frame Time: 0"), 18, "Frame Time", "positive number"},
        Case{"frame time of 100 s", replaced(kGood, "Frame Time: 0.008333", "Frame Time: 100"), 18, "Frame Time",
             "a frame time of '100' seconds is outside 1e-5 to 60 s (0.01 frames per second)"},
        Case{"frame time of 1e-300 s", replaced(kGood, "Frame Time: 0.008333", "Frame Time: 1e-300"), 18, "Frame Time",
             "is outside 1e-5 to 60 s"},
        Case{"frame time text", replaced(kGood, "Frame Time: 0.008333", "Frame Rate: 120"), 18, "Frame Time", "seconds per frame"},
        Case{"too few values", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8"), 20, "frame 1", "has 8 values, the hierarchy has 9"},
        Case{"too many values", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9 10"), 20, "frame 1", "has 10 values"},
        Case{"value not a number", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 x 8 9"), 20, "Spine Zrotation", "'x' is not a number"},
        Case{"value overflows", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 1e999 5 6 7 8 9"), 20, "Hips Zrotation", "not a finite number"},
        Case{"angle of 1e300 degrees", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 -1e300 9"), 20, "Spine Xrotation",
             "frame 1: '-1e300' degrees is not a recorded angle (at most 1e9 degrees)"},
        Case{"angle of 9e9 degrees", replaced(kGood, "1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 9e9"), 20, "Spine Yrotation",
             "'9e9' degrees"},
        Case{"nan value", replaced(kGood, "1 2 3 4 5 6 7 8 9", "nan 2 3 4 5 6 7 8 9"), 20, "Hips Xposition", "not a number"},
        Case{"NUL byte", replaced(kGood, "1 2 3 4 5 6 7 8 9", std::string("1 2 3 4 5 6 7 8 9\0", 18)), 20, "column 18", "contains a NUL byte (expected a text file"},
        Case{"fewer frames than stated", replaced(kGood, "Frames: 2", "Frames: 3"), 20, "Frames", "'Frames: 3' (line 17) but the file has 2 frame lines"},
        Case{"more frames than stated", replaced(kGood, "Frames: 2", "Frames: 1"), 20, "frame 1", "more frame lines than 'Frames: 1'"},
        Case{"no channels at all",
             "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n\n", 8, "Frames", "no channels"},
        Case{"file ends in block", "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\n", 4, "a", "the file ends inside the block"}),
    [](const ::testing::TestParamInfo<Case>& i) {
      std::string n = i.param.name;
      for (char& ch : n)
        if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
