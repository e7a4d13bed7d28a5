// ASF parser: values of a hand-written skeleton against the text, whitespace/comment/CRLF
// robustness, typed errors naming line and field, and every CMU skeleton in ../shared.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "mocap/asf_parser.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A small but complete skeleton: root -> hip -> knee, root -> spine. Line numbers matter for
// the error tests below (line 1 is the comment).
const char* const kAsf =
    "# hand-written test skeleton\n"      // 1
    ":version 1.10\n"                     // 2
    ":name TestBody\n"                    // 3
    ":units\n"                            // 4
    "  mass 2.0\n"                        // 5
    "  length 0.5\n"                      // 6
    "  angle deg\n"                       // 7
    ":documentation\n"                    // 8
    "  first line\n"                      // 9
    "  second line\n"                     // 10
    ":root\n"                             // 11
    "   order TX TY TZ RX RY RZ\n"        // 12
    "   axis XYZ\n"                       // 13
    "   position 1 2 3\n"                 // 14
    "   orientation 0 0 90\n"             // 15
    ":bonedata\n"                         // 16
    "  begin\n"                           // 17
    "     id 1\n"                         // 18
    "     name hip\n"                     // 19
    "     direction 0 -2 0\n"             // 20
    "     length 3\n"                     // 21
    "     axis 0 0 20  XYZ\n"             // 22
    "    dof rx ry rz\n"                  // 23
    "    limits (-160.0 20.0)\n"          // 24
    "           (-70.0 70.0)\n"           // 25
    "           (-inf inf)\n"             // 26
    "  end\n"                             // 27
    "  begin\n"                           // 28
    "     id 2\n"                         // 29
    "     name knee\n"                    // 30
    "     direction 0 -1 0\n"             // 31
    "     length 4\n"                     // 32
    "     axis 10 20 30 ZYX\n"            // 33
    "    dof rz l\n"                      // 34
    "    limits (-10 170) (0 1)\n"        // 35
    "  end\n"                             // 36
    "  begin\n"                           // 37
    "     id 3\n"                         // 38
    "     name spine\n"                   // 39
    "     direction 0 1 0\n"              // 40
    "     length 5\n"                     // 41
    "     axis 0 0 0 XYZ\n"               // 42
    "  end\n"                             // 43
    ":hierarchy\n"                        // 44
    "  begin\n"                           // 45
    "    root hip spine\n"                // 46
    "    hip knee\n"                      // 47
    "  end\n";                            // 48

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

TEST(AsfParser, ReadsEveryFieldOfAHandWrittenSkeleton) {
  const Skeleton sk = parse_asf(kAsf, "test.asf");
  EXPECT_EQ(sk.version, "1.10");
  EXPECT_EQ(sk.name, "TestBody");
  EXPECT_EQ(sk.documentation, "  first line\n  second line");
  EXPECT_DOUBLE_EQ(sk.units.mass, 2.0);
  EXPECT_DOUBLE_EQ(sk.units.length, 0.5);
  EXPECT_EQ(sk.units.angle, AngleUnit::Degrees);
  ASSERT_EQ(sk.size(), 4);

  const Bone& root = sk.bones[0];
  EXPECT_EQ(root.name, "root");
  EXPECT_EQ(root.parent, -1);
  EXPECT_EQ(root.dofs, (std::vector<Dof>{Dof::TX, Dof::TY, Dof::TZ, Dof::RX, Dof::RY, Dof::RZ}));
  EXPECT_EQ(sk.root_position, Vector3(1, 2, 3));
  EXPECT_NEAR(root.axis_angles.z(), 90 * kDeg, 1e-15);
  // orientation 0 0 90 with axis XYZ: C = Rz(90 deg), which maps x to y.
  EXPECT_TRUE(root.axis_rotation.isApprox((Matrix3() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished(), 1e-15));

  const Bone& hip = sk.bones[static_cast<size_t>(sk.bone_index("hip"))];
  EXPECT_EQ(hip.id, 1);
  EXPECT_EQ(hip.direction, Vector3(0, -1, 0));  // normalised from (0, -2, 0)
  EXPECT_DOUBLE_EQ(hip.length, 3.0);
  EXPECT_EQ(hip.dofs, (std::vector<Dof>{Dof::RX, Dof::RY, Dof::RZ}));
  ASSERT_EQ(hip.limits.size(), 3u);
  EXPECT_NEAR(hip.limits[0].lower, -160 * kDeg, 1e-15);
  EXPECT_NEAR(hip.limits[1].upper, 70 * kDeg, 1e-15);
  EXPECT_TRUE(std::isinf(hip.limits[2].lower) && hip.limits[2].lower < 0);
  EXPECT_TRUE(std::isinf(hip.limits[2].upper) && hip.limits[2].upper > 0);
  EXPECT_EQ(hip.parent, 0);

  const Bone& knee = sk.bones[static_cast<size_t>(sk.bone_index("knee"))];
  EXPECT_EQ(knee.dofs, (std::vector<Dof>{Dof::RZ, Dof::L}));
  ASSERT_EQ(knee.limits.size(), 2u);
  EXPECT_NEAR(knee.limits[0].upper, 170 * kDeg, 1e-15);  // rotation: converted
  EXPECT_DOUBLE_EQ(knee.limits[1].upper, 1.0);            // length dof: not converted
  EXPECT_EQ(knee.axis_order.to_string(), "ZYX");
  // axis 10 20 30 ZYX: Z applied first, then Y, then X -> C = Rx(10) Ry(20) Rz(30).
  const Matrix3 expected = rotation_about(Axis::X, 10 * kDeg) * rotation_about(Axis::Y, 20 * kDeg) *
                           rotation_about(Axis::Z, 30 * kDeg);
  EXPECT_TRUE(knee.axis_rotation.isApprox(expected, 1e-14));
  EXPECT_EQ(sk.bones[static_cast<size_t>(knee.parent)].name, "hip");

  const Bone& spine = sk.bones[static_cast<size_t>(sk.bone_index("spine"))];
  EXPECT_TRUE(spine.dofs.empty());
  EXPECT_EQ(root.children, (std::vector<int>{sk.bone_index("hip"), sk.bone_index("spine")}));
  // Topological order: parents before children.
  ASSERT_EQ(sk.topological_order.size(), 4u);
  std::vector<int> position(4);
  for (int i = 0; i < 4; ++i) position[static_cast<size_t>(sk.topological_order[static_cast<size_t>(i)])] = i;
  for (int b = 1; b < 4; ++b)
    EXPECT_LT(position[static_cast<size_t>(sk.bones[static_cast<size_t>(b)].parent)], position[static_cast<size_t>(b)]);
}

TEST(AsfParser, AxisRotationFollowsTheAxisOrder) {
  // The same angles in every order: C = product of the elementary rotations, first letter
  // applied first (rightmost).
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (const char* order : orders) {
    const std::string text = replace_line(kAsf, 42, std::string("axis 15 -25 40 ") + order);
    const Skeleton sk = parse_asf(text, "t.asf");
    const Bone& spine = sk.bones[static_cast<size_t>(sk.bone_index("spine"))];
    Matrix3 C = Matrix3::Identity();
    const Vector3 angles(15 * kDeg, -25 * kDeg, 40 * kDeg);
    for (int i = 0; i < 3; ++i) {
      const int a = order[i] - 'X';
      C = rotation_about(static_cast<Axis>(a), angles[a]) * C;
    }
    EXPECT_TRUE(spine.axis_rotation.isApprox(C, 1e-14)) << order;
  }
}

TEST(AsfParser, CrlfTabsCommentsAndBlankLinesGiveTheSameSkeleton) {
  std::string messy;
  for (const char* p = kAsf; *p; ++p) {
    if (*p == '\n') messy += "   # trailing comment\r\n\r\n\t \r\n";
    else if (*p == ' ') messy += "\t";
    else messy += *p;
  }
  const Skeleton a = parse_asf(kAsf, "a.asf");
  const Skeleton b = parse_asf(messy, "b.asf");
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    const Bone &x = a.bones[static_cast<size_t>(i)], &y = b.bones[static_cast<size_t>(i)];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.dofs, y.dofs);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.axis_rotation, y.axis_rotation);
    EXPECT_EQ(x.limits.size(), y.limits.size());
  }
  EXPECT_EQ(a.units.length, b.units.length);
}

TEST(AsfParser, RadiansAreKeptAsWritten) {
  std::string text = replace_line(kAsf, 7, "  angle rad");
  text = replace_line(text, 42, "axis 0.5 0 0 XYZ");
  const Skeleton sk = parse_asf(text, "t.asf");
  EXPECT_EQ(sk.units.angle, AngleUnit::Radians);
  EXPECT_DOUBLE_EQ(sk.bones[static_cast<size_t>(sk.bone_index("spine"))].axis_angles.x(), 0.5);
  EXPECT_DOUBLE_EQ(sk.bones[static_cast<size_t>(sk.bone_index("hip"))].limits[0].lower, -160.0);
}

struct AsfErrorCase {
  const char* what;
  std::function<std::string()> make;
  int line;
  const char* field;  // substring expected in ParseError::field()
};

TEST(AsfParser, MalformedInputNamesLineAndField) {
  const std::string base = kAsf;
  const std::vector<AsfErrorCase> cases = {
      {"unknown section", [&] { return replace_line(base, 8, ":colours"); }, 8, "section"},
      {"text before any section", [&] { return "hello\n" + base; }, 1, "section"},
      {"duplicated section", [&] { return replace_line(base, 3, ":version 2"); }, 3, ":version"},
      {"unknown unit", [&] { return replace_line(base, 5, "  weight 2"); }, 5, "units"},
      {"bad angle unit", [&] { return replace_line(base, 7, "  angle grad"); }, 7, "units angle"},
      {"zero length unit", [&] { return replace_line(base, 6, "  length 0"); }, 6, "units length"},
      {"unknown root dof", [&] { return replace_line(base, 12, "order TX TY TQ"); }, 12, "root order"},
      {"root length dof", [&] { return replace_line(base, 12, "order TX L"); }, 12, "root order"},
      {"bad root axis", [&] { return replace_line(base, 13, "axis XXY"); }, 13, "root axis"},
      {"root position count", [&] { return replace_line(base, 14, "position 1 2"); }, 14, "root position"},
      {"non-numeric length", [&] { return replace_line(base, 21, "length abc"); }, 21, "length of hip"},
      {"non-finite length", [&] { return replace_line(base, 21, "length 1e999"); }, 21, "length of hip"},
      {"nan length", [&] { return replace_line(base, 21, "length nan"); }, 21, "length of hip"},
      {"negative length", [&] { return replace_line(base, 21, "length -1"); }, 21, "length of hip"},
      {"direction with two values", [&] { return replace_line(base, 20, "direction 0 1"); }, 20, "direction of hip"},
      {"axis without order", [&] { return replace_line(base, 22, "axis 0 0 20"); }, 22, "axis of hip"},
      {"bad axis order", [&] { return replace_line(base, 22, "axis 0 0 20 XYW"); }, 22, "axis of hip"},
      {"unknown dof", [&] { return replace_line(base, 23, "dof rx rw rz"); }, 23, "dof of hip"},
      {"duplicated dof", [&] { return replace_line(base, 23, "dof rx rx rz"); }, 23, "dof of hip"},
      {"too few limits", [&] { return replace_line(base, 26, ""); }, 17, "limits of hip"},
      {"too many limits", [&] { return replace_line(base, 35, "limits (-10 170) (0 1) (0 2)"); }, 35, "limits of knee"},
      {"a limits line beyond the dofs", [&] { return replace_line(base, 23, "dof rx ry"); }, 26, "limits"},
      {"reversed limits", [&] { return replace_line(base, 25, "(70 -70)"); }, 25, "limits of hip"},
      {"unclosed limit", [&] { return replace_line(base, 25, "(-70 70"); }, 25, "limits of hip"},
      {"unknown bone keyword", [&] { return replace_line(base, 21, "colour red"); }, 21, "bonedata"},
      {"keyword twice", [&] { return replace_line(base, 22, "length 3"); }, 22, "length of hip"},
      {"duplicated bone name", [&] { return replace_line(base, 30, "name hip"); }, 30, "name"},
      {"bone called root", [&] { return replace_line(base, 30, "name root"); }, 30, "name"},
      {"bone name like a keyword", [&] { return replace_line(base, 30, "name :knee"); }, 30, "name"},
      {"duplicated id", [&] { return replace_line(base, 29, "id 1"); }, 28, "id of knee"},
      {"bone without name", [&] { return replace_line(base, 39, ""); }, 37, "bonedata"},
      {"bone without direction", [&] { return replace_line(base, 40, ""); }, 37, "bonedata"},
      {"missing end before next begin", [&] { return replace_line(base, 27, ""); }, 28, "bonedata"},
      {"missing end before section", [&] { return replace_line(base, 43, ""); }, 44, "bonedata"},
      {"truncated inside a bone", [&] { return delete_from_line(base, 33); }, 32, "bonedata"},
      {"no hierarchy", [&] { return delete_from_line(base, 44); }, 43, ":hierarchy"},
      {"hierarchy without end", [&] { return delete_from_line(base, 48); }, 47, "hierarchy"},
      {"hierarchy without begin", [&] { return replace_line(base, 45, "root hip"); }, 45, "hierarchy"},
      {"unknown bone in hierarchy", [&] { return replace_line(base, 47, "hip shin"); }, 47, "hierarchy"},
      {"unknown parent in hierarchy", [&] { return replace_line(base, 47, "thigh knee"); }, 47, "hierarchy"},
      {"two parents", [&] { return replace_line(base, 47, "spine hip knee"); }, 47, "hierarchy"},
      {"root as a child", [&] { return replace_line(base, 47, "hip root"); }, 47, "hierarchy"},
      {"bone not connected", [&] { return replace_line(base, 47, ""); }, 44, "hierarchy"},
      {"cycle", [&] { return replace_line(replace_line(base, 46, "root spine"), 47, "hip knee\nknee hip"); }, 44, "hierarchy"},
      {"no root section", [&] { return std::string(":version 1\n"); }, 1, ":root"},
      {"empty text", [&] { return std::string(); }, 0, ":root"},
  };
  for (const AsfErrorCase& c : cases) {
    const std::string text = c.make();
    try {
      parse_asf(text, "bad.asf");
      ADD_FAILURE() << c.what << ": no error";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "bad.asf") << c.what;
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
      EXPECT_NE(e.field().find(c.field), std::string::npos) << c.what << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.what << ": wrong exception type: " << e.what();
    }
  }
}

TEST(AsfParser, CapsTheNumberOfBones) {
  AsfLimits limits;
  limits.max_bones = 2;
  EXPECT_THROW(parse_asf(kAsf, "t.asf", limits), ParseError);
  limits.max_bones = 3;
  EXPECT_NO_THROW(parse_asf(kAsf, "t.asf", limits));
}

TEST(AsfParser, ParsesEveryCmuSkeleton) {
  MOCAP_SHARED_TEXT("data/cmu/MANIFEST.tsv", manifest);
  std::istringstream in(manifest);
  std::string line;
  int parsed = 0;
  while (std::getline(in, line)) {
    const std::string file = line.substr(0, line.find('\t'));
    if (file.size() < 4 || file.substr(file.size() - 4) != ".asf") continue;
    std::string text;  // MANIFEST.tsv may list files (extra/...) not present on this machine
    if (!mocap_test::read_file(mocap_test::shared_path("data/cmu/" + file), text)) continue;
    const Skeleton sk = parse_asf(text, file);
    ++parsed;
    // Structural facts any CMU skeleton satisfies: a connected tree, unit directions, the
    // root's six dofs, at most three rotational dofs per bone, limits matching dofs.
    EXPECT_EQ(sk.topological_order.size(), sk.bones.size()) << file;
    EXPECT_EQ(sk.bones[0].dofs.size(), 6u) << file;
    EXPECT_GT(sk.units.length, 0) << file;
    for (size_t b = 1; b < sk.bones.size(); ++b) {
      const Bone& bone = sk.bones[b];
      EXPECT_NEAR(bone.direction.norm(), 1.0, 1e-12) << file << " " << bone.name;
      EXPECT_LE(bone.dofs.size(), 3u) << file << " " << bone.name;
      EXPECT_TRUE(bone.limits.empty() || bone.limits.size() == bone.dofs.size());
      EXPECT_GE(bone.parent, 0);
    }
    for (const char* name : {"lfemur", "rtibia", "head", "thorax", "lowerback"})
      EXPECT_GE(sk.find_bone(name), 0) << file << " lacks " << name;
  }
  EXPECT_GT(parsed, 0);
}
