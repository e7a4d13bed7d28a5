// Joint mapping: built-in conventions, the name + structure matcher on conventions it has no
// table for, the hierarchy check, mapping files, and the missing-joint error.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/common_joints.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/mapped_curve.hpp"

namespace {

using namespace lieshape;
using namespace lieshape::mocap;

// A BVH text of the canonical (CMU ASF) hierarchy with joints renamed by `names` (a joint
// renamed to "" is left out: its children hang from its parent); `extra_root` adds one above.
std::string hierarchy_bvh(const std::map<std::string, std::string>& names, const std::string& extra_root = "") {
  std::map<std::string, std::vector<std::string>> children;
  for (const auto& j : canonical_joints())
    if (j.parent) children[j.parent].push_back(j.name);
  auto name = [&](const std::string& c) {
    const auto it = names.find(c);
    return it == names.end() ? c : it->second;
  };
  int channels = 0;
  std::function<void(const std::string&, int, bool)> emit;
  std::string out = "HIERARCHY\n";
  emit = [&](const std::string& c, int depth, bool root) {
    const std::string pad(static_cast<size_t>(depth), ' ');
    const bool kept = root || !name(c).empty();
    if (kept) {
      out += pad + (root ? "ROOT " : "JOINT ") + name(c) + "\n" + pad + "{\n" + pad + " OFFSET 0 1 0\n" + pad +
             " CHANNELS 3 Zrotation Xrotation Yrotation\n";
      channels += 3;
    }
    for (const auto& k : children[c]) emit(k, depth + 1, false);
    if (kept && children[c].empty()) out += pad + " End Site\n" + pad + " {\n" + pad + "  OFFSET 0 1 0\n" + pad + " }\n";
    if (kept) out += pad + "}\n";
  };
  if (!extra_root.empty()) {
    out += "ROOT " + extra_root + "\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n";
    channels += 3;
    emit("root", 1, false);
    out += "}\n";
  } else {
    emit("root", 0, true);
  }
  out += "MOTION\nFrames: 2\nFrame Time: 0.0333333\n";
  for (int f = 0; f < 2; ++f) {
    for (int i = 0; i < channels; ++i) out += (i ? " " : "") + std::to_string((i * 7 + f * 3) % 40 - 20);
    out += "\n";
  }
  return out;
}

Skeleton skeleton_of(const std::string& bvh) { return acclaim_from_bvh(parse_bvh(bvh, "x.bvh")).skeleton; }

// Every canonical joint that `names` renames to a non-empty name must map to that joint.
void expect_maps(const std::map<std::string, std::string>& names, const std::vector<std::string>& must,
                 const std::string& extra_root = "") {
  const Skeleton sk = skeleton_of(hierarchy_bvh(names, extra_root));
  const JointMapping m = match_joints(sk);
  for (const std::string& c : must) {
    const auto it = names.find(c);
    const std::string want = it == names.end() ? c : it->second;
    const int b = m.bone(c);
    EXPECT_GE(b, 0) << c << " not mapped\n" << describe_mapping(m, sk);
    if (b >= 0) EXPECT_EQ(sk.bones[static_cast<size_t>(b)].name, want) << c << "\n" << describe_mapping(m, sk);
  }
}

const std::vector<std::string> kCore = {"root",     "lowerback", "upperback", "thorax",   "lowerneck", "head",
                                        "lfemur",   "ltibia",    "lfoot",     "rfemur",   "rtibia",    "rfoot",
                                        "lclavicle", "lhumerus", "lradius",   "lwrist",   "rclavicle", "rhumerus",
                                        "rradius",  "rwrist"};

std::vector<std::string> with(std::vector<std::string> v, std::initializer_list<const char*> more) {
  for (const char* m : more) v.push_back(m);
  return v;
}

std::map<std::string, std::string> sided(std::map<std::string, std::string> trunk,
                                         const std::map<std::string, std::pair<std::string, std::string>>& limbs) {
  for (const auto& [canon, lr] : limbs) {
    trunk["l" + canon] = lr.first;
    trunk["r" + canon] = lr.second;
  }
  return trunk;
}

TEST(JointMapping, CmuAsfNamesMapOntoThemselves) {
  const Skeleton sk = skeleton_of(hierarchy_bvh({}));
  const JointMapping m = match_joints(sk);
  EXPECT_EQ(m.bones.size(), canonical_joints().size());
  EXPECT_TRUE(m.identity(sk));
}

TEST(JointMapping, CmuBvhConversionNames) {
  std::map<std::string, std::string> n;
  for (const auto& [canon, joint] : builtin_conventions()[0].joints) n[canon] = joint;
  expect_maps(n, with(kCore, {"upperneck", "lhipjoint", "ltoes", "lhand", "lthumb"}));
}

TEST(JointMapping, MixamoWithPrefixAndNoHipJointsOrUpperNeck) {
  auto n = sided({{"root", "mixamorig:Hips"}, {"lowerback", "mixamorig:Spine"}, {"upperback", "mixamorig:Spine1"},
                  {"thorax", "mixamorig:Spine2"}, {"lowerneck", "mixamorig:Neck"}, {"upperneck", ""},
                  {"head", "mixamorig:Head"}},
                 {{"hipjoint", {"", ""}}, {"femur", {"mixamorig:LeftUpLeg", "mixamorig:RightUpLeg"}},
                  {"tibia", {"mixamorig:LeftLeg", "mixamorig:RightLeg"}}, {"foot", {"mixamorig:LeftFoot", "mixamorig:RightFoot"}},
                  {"toes", {"mixamorig:LeftToeBase", "mixamorig:RightToeBase"}},
                  {"clavicle", {"mixamorig:LeftShoulder", "mixamorig:RightShoulder"}},
                  {"humerus", {"mixamorig:LeftArm", "mixamorig:RightArm"}},
                  {"radius", {"mixamorig:LeftForeArm", "mixamorig:RightForeArm"}},
                  {"wrist", {"mixamorig:LeftHand", "mixamorig:RightHand"}}, {"hand", {"", ""}}, {"fingers", {"", ""}},
                  {"thumb", {"", ""}}});
  expect_maps(n, kCore);
  const Skeleton sk = skeleton_of(hierarchy_bvh(n));
  EXPECT_LT(match_joints(sk).bone("upperneck"), 0);
}

// MotionBuilder / HumanIK: every name carries the character's prefix (Character1_, C1_, X_). A
// prefix that three quarters of the joints share is the skeleton's, not part of a joint's name;
// side prefixes (L_, R_) cover only half and stay.
TEST(JointMapping, ASkeletonWidePrefixIsNotPartOfTheNames) {
  for (const std::string prefix : {"Character1_", "C1_", "X_", "Char-"}) {
    std::map<std::string, std::string> n;
    for (const auto& [canon, joint] : builtin_conventions()[0].joints) n[canon] = prefix + joint;
    expect_maps(n, with(kCore, {"lhipjoint", "ltoes"}));
  }
  auto lr = sided({{"root", "Pelvis"}, {"lowerback", "Spine"}, {"upperback", "Spine1"}, {"thorax", "Chest"},
                   {"lowerneck", "Neck"}, {"upperneck", ""}, {"head", "Head"}},
                  {{"hipjoint", {"", ""}}, {"femur", {"L_Thigh", "R_Thigh"}}, {"tibia", {"L_Calf", "R_Calf"}},
                   {"foot", {"L_Foot", "R_Foot"}}, {"toes", {"", ""}}, {"clavicle", {"L_Clavicle", "R_Clavicle"}},
                   {"humerus", {"L_UpperArm", "R_UpperArm"}}, {"radius", {"L_Forearm", "R_Forearm"}},
                   {"wrist", {"L_Hand", "R_Hand"}}, {"hand", {"", ""}}, {"fingers", {"", ""}}, {"thumb", {"", ""}}});
  expect_maps(lr, kCore);
}

TEST(JointMapping, UnrealStyleSuffixes) {
  auto n = sided({{"root", "pelvis"}, {"lowerback", "spine_01"}, {"upperback", "spine_02"}, {"thorax", "spine_03"},
                  {"lowerneck", "neck_01"}, {"upperneck", "neck_02"}, {"head", "head"}},
                 {{"hipjoint", {"hip_l", "hip_r"}}, {"femur", {"thigh_l", "thigh_r"}}, {"tibia", {"calf_l", "calf_r"}},
                  {"foot", {"foot_l", "foot_r"}}, {"toes", {"ball_l", "ball_r"}}, {"clavicle", {"clavicle_l", "clavicle_r"}},
                  {"humerus", {"upperarm_l", "upperarm_r"}}, {"radius", {"lowerarm_l", "lowerarm_r"}},
                  {"wrist", {"hand_l", "hand_r"}}, {"hand", {"", ""}}, {"fingers", {"", ""}}, {"thumb", {"thumb_01_l", "thumb_01_r"}}});
  expect_maps(n, with(kCore, {"upperneck", "lhipjoint", "rhipjoint", "ltoes", "lthumb"}));
}

TEST(JointMapping, CharacterCreatorPrefixAndExtraRoot) {
  auto n = sided({{"root", "CC_Base_Hip"}, {"lowerback", "CC_Base_Waist"}, {"upperback", "CC_Base_Spine01"},
                  {"thorax", "CC_Base_Spine02"}, {"lowerneck", "CC_Base_NeckTwist01"}, {"upperneck", "CC_Base_NeckTwist02"},
                  {"head", "CC_Base_Head"}},
                 {{"hipjoint", {"", ""}}, {"femur", {"CC_Base_L_Thigh", "CC_Base_R_Thigh"}},
                  {"tibia", {"CC_Base_L_Calf", "CC_Base_R_Calf"}}, {"foot", {"CC_Base_L_Foot", "CC_Base_R_Foot"}},
                  {"toes", {"CC_Base_L_ToeBase", "CC_Base_R_ToeBase"}},
                  {"clavicle", {"CC_Base_L_Clavicle", "CC_Base_R_Clavicle"}},
                  {"humerus", {"CC_Base_L_Upperarm", "CC_Base_R_Upperarm"}},
                  {"radius", {"CC_Base_L_Forearm", "CC_Base_R_Forearm"}}, {"wrist", {"CC_Base_L_Hand", "CC_Base_R_Hand"}},
                  {"hand", {"", ""}}, {"fingers", {"", ""}}, {"thumb", {"", ""}}});
  expect_maps(n, with(kCore, {"upperneck", "ltoes"}), "CC_Base_BoneRoot");
}

TEST(JointMapping, SmplStyleShoulderAndFootAreSettledByTheHierarchy) {
  // SMPL: L_Hip is the thigh joint, L_Collar -> L_Shoulder (humerus) -> L_Elbow, L_Ankle -> L_Foot (toes).
  auto n = sided({{"root", "Pelvis"}, {"lowerback", "Spine1"}, {"upperback", "Spine2"}, {"thorax", "Spine3"},
                  {"lowerneck", "Neck"}, {"upperneck", ""}, {"head", "Head"}},
                 {{"hipjoint", {"", ""}}, {"femur", {"L_Hip", "R_Hip"}}, {"tibia", {"L_Knee", "R_Knee"}},
                  {"foot", {"L_Ankle", "R_Ankle"}}, {"toes", {"L_Foot", "R_Foot"}}, {"clavicle", {"L_Collar", "R_Collar"}},
                  {"humerus", {"L_Shoulder", "R_Shoulder"}}, {"radius", {"L_Elbow", "R_Elbow"}},
                  {"wrist", {"L_Wrist", "R_Wrist"}}, {"hand", {"L_Hand", "R_Hand"}}, {"fingers", {"", ""}}, {"thumb", {"", ""}}});
  expect_maps(n, with(kCore, {"ltoes", "rtoes", "lhand"}));
}

TEST(JointMapping, BlenderStyleDotSuffixes) {
  auto n = sided({{"root", "hips"}, {"lowerback", "spine"}, {"upperback", "spine.001"}, {"thorax", "chest"},
                  {"lowerneck", "neck"}, {"upperneck", "neck.001"}, {"head", "head"}},
                 {{"hipjoint", {"", ""}}, {"femur", {"thigh.L", "thigh.R"}}, {"tibia", {"shin.L", "shin.R"}},
                  {"foot", {"foot.L", "foot.R"}}, {"toes", {"toe.L", "toe.R"}}, {"clavicle", {"shoulder.L", "shoulder.R"}},
                  {"humerus", {"upper_arm.L", "upper_arm.R"}}, {"radius", {"forearm.L", "forearm.R"}},
                  {"wrist", {"hand.L", "hand.R"}}, {"hand", {"", ""}}, {"fingers", {"", ""}}, {"thumb", {"", ""}}});
  expect_maps(n, with(kCore, {"upperneck", "ltoes"}));
}

TEST(JointMapping, NamesThatContradictTheHierarchyAreDropped) {
  // "left knee" above "left thigh": the thigh is found, the knee is not below it.
  const Skeleton sk = skeleton_of(hierarchy_bvh({{"lfemur", "LeftKnee"}, {"ltibia", "LeftThigh"}}));
  const JointMapping m = match_joints(sk);
  EXPECT_EQ(sk.bones[static_cast<size_t>(m.bone("lfemur"))].name, "LeftThigh");
  EXPECT_LT(m.bone("ltibia"), 0) << describe_mapping(m, sk);
}

TEST(JointMapping, MappingFileOverridesAndDescribeRoundTrips) {
  const Skeleton sk = skeleton_of(hierarchy_bvh({{"lfemur", "Bein links"}, {"ltibia", "Knie links"}}));
  EXPECT_LT(match_joints(sk).bone("lfemur"), 0);
  const JointMapOverrides o = parse_joint_map("# German names\nlfemur\tBein links\nltibia\t Knie links \nltoes\t-\n", "map.tsv");
  const JointMapping m = match_joints(sk, o, "x.bvh");
  EXPECT_EQ(sk.bones[static_cast<size_t>(m.bone("lfemur"))].name, "Bein links");
  EXPECT_EQ(m.how.at("lfemur"), "file");
  EXPECT_LT(m.bone("ltoes"), 0);
  // describe_mapping's table is itself a mapping file giving the same mapping.
  const JointMapping again = match_joints(sk, parse_joint_map(describe_mapping(m, sk), "described.tsv"));
  EXPECT_EQ(again.bones, m.bones);
}

// A map for a rig that keeps CMU's name for its root ("root<TAB>root") must still leave the CMU
// ASF rows of a study alone: lines that rename decide where it applies (it used to apply to every
// ASF skeleton, and failed there on its other joints).
TEST(JointMapping, AMapAppliesWhereItsRenamingLinesDo) {
  const Skeleton cmu = skeleton_of(hierarchy_bvh({}));
  const Skeleton rig = skeleton_of(hierarchy_bvh({{"head", "Bone.016"}, {"lfemur", "Bone.002"}}));
  const JointMapOverrides keeps_root = parse_joint_map("root\troot\nhead\tBone.016\nlfemur\tBone.002\n", "m.tsv");
  EXPECT_FALSE(mapping_applies(cmu, keeps_root));
  EXPECT_TRUE(mapping_applies(rig, keeps_root));
  // Identity lines alone apply where those joints are; "-" lines alone everywhere.
  const JointMapOverrides identity = parse_joint_map("root\troot\n", "m.tsv");
  EXPECT_TRUE(mapping_applies(cmu, identity));
  EXPECT_FALSE(mapping_applies(skeleton_of(hierarchy_bvh({{"root", "Hips"}})), identity));
  EXPECT_TRUE(mapping_applies(cmu, parse_joint_map("ltoes\t-\n", "m.tsv")));
}

TEST(JointMapping, MappingFileErrorsNameLineAndField) {
  try {
    parse_joint_map("lfemur\tA\nleftknee\tB\n", "m.tsv");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "canonical");
  }
  EXPECT_THROW(parse_joint_map("lfemur A\n", "m.tsv"), ParseError);
  EXPECT_THROW(parse_joint_map("lfemur\tA\nlfemur\tB\n", "m.tsv"), ParseError);
  // One joint for two canonical joints: refused, naming both lines ('-' may repeat).
  try {
    parse_joint_map("lfemur\tthigh.L\nltibia\t-\nrtibia\t-\nrfemur\tthigh.L\n", "m.tsv");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "joint");
    EXPECT_NE(std::string(e.what()).find("already mapped to lfemur on line 1"), std::string::npos) << e.what();
  }
  const Skeleton sk = skeleton_of(hierarchy_bvh({}));
  EXPECT_THROW(match_joints(sk, parse_joint_map("lfemur\tNoSuchJoint\n", "m.tsv"), "x.bvh"), InvalidArgument);
}

// A map's own mistakes are reported at its line: a joint name with a typo (with the skeleton's
// closest names), a file with no mapping line, and entries the hierarchy check drops (whose "Fix"
// is then to correct those lines, not to write a mapping file).
TEST(JointMapping, AMapsMistakesAreReportedAtItsLines) {
  const Skeleton sk = skeleton_of(hierarchy_bvh({{"lfemur", "LeftUpLeg"}, {"ltibia", "LeftLeg"}}));
  try {
    match_joints(sk, parse_joint_map("# rig\nltibia\tLeftLeg\nlfemur\tLeftUpLg\n", "rig.map"), "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("walk.bvh: the joint mapping names 'LeftUpLg' for lfemur (rig.map line 3)"), std::string::npos) << w;
    EXPECT_NE(w.find("closest of its joint names: 'LeftUpLeg'"), std::string::npos) << w;
  }
  // Nothing close: no suggestion.
  try {
    match_joints(sk, parse_joint_map("lfemur\tQwertzuiop\n", "rig.map"), "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()).find("closest"), std::string::npos) << e.what();
  }
  for (const char* empty : {"", "# only a comment\n\n", "canonical\tjoint\thow\n"}) {
    try {
      parse_joint_map(empty, "empty.map");
      FAIL() << empty;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "empty.map");
      EXPECT_NE(std::string(e.what()).find("no mapping line"), std::string::npos) << e.what();
    }
  }
  // An unknown canonical name gets the closest canonical ones; a huge name is not echoed in full.
  for (const auto& [line, closest] : {std::pair{"hed\tHead\n", "'head'"}, std::pair{"LFemur\tX\n", "'lfemur'"},
                                      std::pair{"rthumbs\tX\n", "'rthumb'"}}) {
    try {
      parse_joint_map(line, "rig.map");
      FAIL() << line;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("the closest of the canonical names: ") + closest), std::string::npos)
          << e.what();
    }
  }
  try {
    match_joints(sk, parse_joint_map("lfemur\t" + std::string(100000, 'x') + "\n", "rig.map"), "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_LT(std::string(e.what()).size(), 400u);
  }
  // A root that does not rotate (an armature joint above the hips, no rotation channels) would
  // lose the pelvis's motion: refused, naming its one child.
  {
    std::string bvh = hierarchy_bvh({}, "Armature");
    const size_t at = bvh.find("CHANNELS", bvh.find("ROOT Armature"));
    bvh.replace(at, bvh.find('\n', at) - at, "CHANNELS 0");
    // ... and the armature's three values dropped from each frame.
    std::istringstream in(bvh.substr(bvh.find("Frame Time")));
    std::string rebuilt = bvh.substr(0, bvh.find("Frame Time")), line;
    std::getline(in, line);
    rebuilt += line + "\n";
    while (std::getline(in, line)) {
      std::istringstream values(line);
      std::string v;
      for (int k = 0; k < 3; ++k) values >> v;
      std::getline(values, v);
      rebuilt += v + "\n";
    }
    bvh = rebuilt;
    const Skeleton armature = skeleton_of(bvh);
    try {
      match_joints(armature, parse_joint_map("root\tArmature\n", "rig.map"), "walk.bvh");
      FAIL();
    } catch (const InvalidArgument& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("names 'Armature' for root (rig.map line 1), but that joint does not rotate"), std::string::npos) << w;
      EXPECT_NE(w.find("probably its one child 'root'"), std::string::npos) << w;
    }
    EXPECT_EQ(armature.bones[static_cast<size_t>(match_joints(armature).bone("root"))].name, "root");
  }
  // The left shin mapped onto the lower neck, which is not below the left thigh: dropped.
  const JointMapping dropped = match_joints(sk, parse_joint_map("lfemur\tLeftUpLeg\nltibia\tlowerneck\n", "rig.map"), "walk.bvh");
  EXPECT_LT(dropped.bone("ltibia"), 0) << describe_mapping(dropped, sk);
  ASSERT_EQ(dropped.dropped_from_file.count("ltibia"), 1u);
  try {
    require_joints(dropped, {"lfemur", "ltibia"}, "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("the mapping file's lines for ltibia (rig.map line 2) name joints that break the hierarchy"),
              std::string::npos) << w;
    EXPECT_EQ(w.find("list them in a mapping file"), std::string::npos) << w;
    EXPECT_NE(w.find("ltibia -> 'lowerneck' (rig.map line 2) dropped: it is not below 'LeftUpLeg'"), std::string::npos) << w;
  }
  // A root line on the knee drops the right lines below it: the root's line is named first.
  const JointMapping knee = match_joints(
      sk, parse_joint_map("root\tLeftLeg\nrfemur\trfemur\nrtibia\trtibia\nhead\thead\nlowerback\tlowerback\n", "rig.map"),
      "walk.bvh");
  try {
    require_joints(knee, {"rfemur", "rtibia", "head", "lowerback"}, "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("4 of the mapping file's lines were dropped for not being below the joint it names "
                                         "for root, 'LeftLeg' (rig.map line 1): check that line first"),
              std::string::npos)
        << e.what();
  }
  // A left line naming a joint whose name says right: refused (a swapped map compares the mirror).
  const Skeleton sided = skeleton_of(hierarchy_bvh({{"lfemur", "LeftUpLeg"}, {"rfemur", "RightUpLeg"}, {"lhumerus", "arm.L"}}));
  try {
    match_joints(sided, parse_joint_map("rfemur\tLeftUpLeg\nlfemur\tRightUpLeg\n", "rig.map"), "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("names 'RightUpLeg' for lfemur (rig.map line 2), but its name says right"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(match_joints(sided, parse_joint_map("rhumerus\tarm.L\n", "rig.map"), "walk.bvh"), InvalidArgument);
  EXPECT_NO_THROW(match_joints(sided, parse_joint_map("lhumerus\tarm.L\nlowerback\tlowerback\n", "rig.map"), "walk.bvh"));
  // A joint the map did not name still gets the general fix.
  const Skeleton no_head = skeleton_of(hierarchy_bvh({{"lfemur", "LeftUpLeg"}, {"ltibia", "LeftLeg"}, {"head", ""}}));
  const JointMapping both = match_joints(no_head, parse_joint_map("ltibia\tlowerneck\n", "rig.map"), "walk.bvh");
  try {
    require_joints(both, {"ltibia", "head"}, "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("lines for ltibia (rig.map line 1)"), std::string::npos) << w;
    EXPECT_NE(w.find("for the others, list them in a mapping file"), std::string::npos) << w;
  }
}

TEST(JointMapping, MissingJointsErrorNamesTheFileTheJointsAndTheFix) {
  const Skeleton sk = skeleton_of(hierarchy_bvh({{"lfemur", "Bein"}, {"ltibia", "Knie"}, {"upperneck", ""}}));
  const JointMapping m = match_joints(sk);
  try {
    resolve_mapped_joints(sk, m, {"root", "lfemur", "ltibia", "upperneck", "head"}, "walk.bvh");
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("walk.bvh"), std::string::npos) << w;
    EXPECT_NE(w.find("lfemur, ltibia, upperneck"), std::string::npos) << w;
    EXPECT_NE(w.find("--joint-map"), std::string::npos) << w;
    EXPECT_NE(w.find("--joints available"), std::string::npos) << w;
    EXPECT_NE(w.find("see `lieshape joints walk.bvh`"), std::string::npos) << w;
  }
  // An AMC motion: `lieshape joints` takes its skeleton, not the .amc.
  try {
    resolve_mapped_joints(sk, m, {"lfemur"}, "walk.amc");
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("see `lieshape joints` on its .asf skeleton"), std::string::npos) << e.what();
  }
}

// Unreal's reference joint is called `root`, above `pelvis`: the CMU name must not win over the
// structure (the spine was shifted by one joint and the distance 0.667 instead of 0.620).
TEST(JointMapping, AReferenceJointNamedRootAboveTheHipsIsNotTheRoot) {
  for (const std::string extra : {"root", "Hips"}) {
    const Skeleton sk = skeleton_of(hierarchy_bvh({{"root", "pelvis"}, {"lowerback", "spine_01"}}, extra));
    const JointMapping m = match_joints(sk);
    ASSERT_GE(m.bone("root"), 0) << extra;
    EXPECT_EQ(sk.bones[static_cast<size_t>(m.bone("root"))].name, "pelvis") << extra;
    EXPECT_EQ(sk.bones[static_cast<size_t>(m.bone("lowerback"))].name, "spine_01") << extra;
    // A mapping file naming the root keeps its choice.
    const JointMapping given = match_joints(sk, parse_joint_map("root\t" + extra + "\n", "m.tsv"));
    EXPECT_EQ(sk.bones[static_cast<size_t>(given.bone("root"))].name, extra);
  }
}

TEST(JointMapping, SkippedJointsAreFoldedIntoTheFactor) {
  // An extra, rotating root above the hips: the canonical root's factor is the hips' world
  // rotation; a child's factor stays its local rotation.
  const SkeletonMotion sm = acclaim_from_bvh(parse_bvh(hierarchy_bvh({}, "Reference"), "x.bvh"));
  const JointMapping m = match_joints(sm.skeleton);
  EXPECT_EQ(sm.skeleton.bones[static_cast<size_t>(m.bone("root"))].name, "root");
  const MappedJoints j = resolve_mapped_joints(sm.skeleton, m, {"root", "lowerback"}, "x.bvh");
  ASSERT_EQ(j.paths[0].size(), 2u);
  EXPECT_EQ(j.paths[1].size(), 1u);
  const auto c = mapped_rotation_curve(sm.skeleton, sm.motion, {0, 2}, j);
  const auto values = sm.motion.frame(1);
  const Matrix3 expect = local_rotation(sm.skeleton.bones[0], values.data()) *
                         local_rotation(sm.skeleton.bones[1], values.data() + sm.motion.offsets[1]);
  EXPECT_NEAR((c.point(1).rotation(0) - expect).norm(), 0, 1e-15);
}

// The joints every clip has, in the order asked for; under mirror invariance a joint goes with its
// partner (a rig without lclavicle loses rclavicle too), midline joints stay.
TEST(CommonJoints, EveryClipsJointsInOrderAndBothSidesUnderMirror) {
  const std::vector<std::string> wanted{"root", "upperneck", "lclavicle", "rclavicle", "lfemur", "rfemur", "head"};
  const std::vector<std::vector<std::string>> mapped{
      {"head", "rfemur", "lfemur", "rclavicle", "lclavicle", "upperneck", "root"},
      {"root", "rclavicle", "lfemur", "rfemur", "head", "upperneck"},  // no lclavicle
      {"root", "lclavicle", "rclavicle", "lfemur", "rfemur", "head"},  // no upperneck
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(common_joints(mapped, wanted, false), (V{"root", "rclavicle", "lfemur", "rfemur", "head"}));
  EXPECT_EQ(common_joints(mapped, wanted, true), (V{"root", "lfemur", "rfemur", "head"}));
  EXPECT_EQ(common_joints({}, wanted, true), wanted);  // no clip: nothing is missing
  EXPECT_EQ(common_joints(mapped, {"lclavicle"}, false), V{});
}

}  // namespace
