// Curves from motions: the default SO(3)^n convention (local rotations C M C^-1), joint
// selection, frame ranges, the thesis preset's slot layout and rotation formula, and SE(3)^n
// world poses against forward kinematics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/motion_curve.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;
using namespace lieshape::mocap;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Matrix3 Rx(double deg) { return rotation_about(Axis::X, deg * kDeg); }
Matrix3 Ry(double deg) { return rotation_about(Axis::Y, deg * kDeg); }
Matrix3 Rz(double deg) { return rotation_about(Axis::Z, deg * kDeg); }

// root -> arm (axis 0 0 90, dof rx ry rz) -> hand (dof rz rx); root -> tail (no dofs).
const char* const kAsf =
    ":units\n length 1\n angle deg\n"
    ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
    ":bonedata\n"
    " begin\n name arm\n direction 1 0 0\n length 2\n axis 0 0 90 XYZ\n dof rx ry rz\n end\n"
    " begin\n name hand\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n dof rz rx\n end\n"
    " begin\n name tail\n direction 0 -1 0\n length 1\n axis 0 0 0 XYZ\n end\n"
    ":hierarchy\n begin\n root arm tail\n arm hand\n end\n";

const char* const kAmc =
    ":FULLY-SPECIFIED\n:DEGREES\n"
    "1\nroot 1 2 3 10 0 0\narm 90 0 0\nhand 0 0\n"
    "2\nroot 2 2 3 0 20 0\narm 0 30 0\nhand 40 10\n"
    "3\nroot 3 2 3 0 0 30\narm 10 20 30\nhand 90 -90\n"
    "4\nroot 4 2 3 5 6 7\narm -10 -20 -30\nhand 1 2\n";

struct Fixture {
  Skeleton sk = parse_asf(kAsf, "t.asf");
  Motion m = parse_amc(kAmc, "t.amc", sk);
};

// Rotation values (degrees) of the fixture, per frame: root (rx ry rz), arm (rx ry rz), hand (rz rx).
const double kRoot[4][3] = {{10, 0, 0}, {0, 20, 0}, {0, 0, 30}, {5, 6, 7}};
const double kArm[4][3] = {{90, 0, 0}, {0, 30, 0}, {10, 20, 30}, {-10, -20, -30}};
const double kHand[4][2] = {{0, 0}, {40, 10}, {90, -90}, {1, 2}};

}  // namespace

TEST(MotionCurve, DefaultJointsAreTheRotatingBonesRootFirst) {
  Fixture f;
  EXPECT_EQ(default_curve_joints(f.sk), (std::vector<std::string>{"root", "arm", "hand"}));
}

TEST(MotionCurve, DefaultCurveHoldsLocalRotationsCMCInverse) {
  Fixture f;
  const curve::DiscreteCurve c = joint_rotation_curve(f.sk, f.m, all_frames(f.m));
  ASSERT_EQ(c.group(), (lie::ProductGroup{lie::GroupKind::SO3, 3}));
  ASSERT_EQ(c.size(), 4);
  EXPECT_NEAR(c.grid()[1], 1.0 / 3.0, 1e-15);
  const Matrix3 C_arm = Rz(90);  // axis 0 0 90
  for (int k = 0; k < 4; ++k) {
    const Matrix3 root = Rz(kRoot[k][2]) * Ry(kRoot[k][1]) * Rx(kRoot[k][0]);
    const Matrix3 arm = C_arm * (Rz(kArm[k][2]) * Ry(kArm[k][1]) * Rx(kArm[k][0])) * C_arm.transpose();
    const Matrix3 hand = Rx(kHand[k][1]) * Rz(kHand[k][0]);  // dof rz rx: rz applied first
    EXPECT_TRUE(c.point(k).rotation(0).isApprox(root, 1e-14)) << k;
    EXPECT_TRUE(c.point(k).rotation(1).isApprox(arm, 1e-14)) << k;
    EXPECT_TRUE(c.point(k).rotation(2).isApprox(hand, 1e-14)) << k;
  }
  // Frame 0: arm rx = 90 about its local x = global y.
  EXPECT_TRUE(c.point(0).rotation(1).isApprox(Ry(90), 1e-14));
}

TEST(MotionCurve, AmcAnglesOptionAndJointSelection) {
  Fixture f;
  RotationCurveOptions opt;
  opt.joints = {"hand", "arm"};
  opt.rotation = JointRotation::AmcAngles;
  const curve::DiscreteCurve c = joint_rotation_curve(f.sk, f.m, {1, 3}, opt);
  ASSERT_EQ(c.group().factors, 2);
  ASSERT_EQ(c.size(), 2);
  for (int k = 0; k < 2; ++k) {
    const int frame = k + 1;
    EXPECT_TRUE(c.point(k).rotation(0).isApprox(Rx(kHand[frame][1]) * Rz(kHand[frame][0]), 1e-14));
    EXPECT_TRUE(c.point(k).rotation(1).isApprox(
        Rz(kArm[frame][2]) * Ry(kArm[frame][1]) * Rx(kArm[frame][0]), 1e-14));
  }
  opt.joints = {"arm", "elbow"};
  EXPECT_THROW(joint_rotation_curve(f.sk, f.m, {0, 4}, opt), InvalidArgument);
  opt.joints = {"arm", "arm"};
  EXPECT_THROW(joint_rotation_curve(f.sk, f.m, {0, 4}, opt), InvalidArgument);
}

TEST(MotionCurve, FrameRangesAreZeroBasedEndExclusiveAndChecked) {
  Fixture f;
  const curve::DiscreteCurve all = joint_rotation_curve(f.sk, f.m, {0, 4});
  const curve::DiscreteCurve part = joint_rotation_curve(f.sk, f.m, {2, 4});
  ASSERT_EQ(part.size(), 2);
  EXPECT_TRUE(part.point(0).rotation(1).isApprox(all.point(2).rotation(1), 1e-15));
  EXPECT_TRUE(part.point(1).rotation(1).isApprox(all.point(3).rotation(1), 1e-15));
  for (FrameRange bad : {FrameRange{-1, 3}, FrameRange{0, 5}, FrameRange{2, 3}, FrameRange{3, 1},
                         FrameRange{0, 0}}) {
    EXPECT_THROW(joint_rotation_curve(f.sk, f.m, bad), InvalidArgument) << bad.start << " " << bad.end;
    EXPECT_THROW(joint_pose_curve(f.sk, f.m, bad), InvalidArgument);
  }
  const Skeleton other = parse_asf(std::string(kAsf).replace(std::string(kAsf).find("dof rz rx"), 9, "dof rz"), "o.asf");
  EXPECT_THROW(joint_rotation_curve(other, f.m, {0, 4}), DimensionMismatch);
}

TEST(MotionCurve, PoseCurveHoldsForwardKinematicsWorldPoses) {
  Fixture f;
  PoseCurveOptions opt;
  opt.length_scale = 0.1;
  const curve::DiscreteCurve c = joint_pose_curve(f.sk, f.m, {0, 4}, opt);
  ASSERT_EQ(c.group(), (lie::ProductGroup{lie::GroupKind::SE3, 3}));
  FkOptions fk;
  fk.length_scale = 0.1;
  for (int k = 0; k < 4; ++k) {
    const auto poses = forward_kinematics(f.sk, f.m, k, fk);
    const int bones[] = {0, f.sk.bone_index("arm"), f.sk.bone_index("hand")};
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(c.point(k).rotation(i).isApprox(poses[static_cast<size_t>(bones[i])].rotation, 1e-14));
      EXPECT_LT((c.point(k).translation(i) - poses[static_cast<size_t>(bones[i])].start).norm(), 1e-14);
    }
    // The root translation is scaled: frame k has root tx = k + 1.
    EXPECT_NEAR(c.point(k).translation(0).x(), 0.1 * (k + 1), 1e-15);
  }
  opt.length_scale = -1;
  EXPECT_THROW(joint_pose_curve(f.sk, f.m, {0, 4}, opt), InvalidArgument);
}

namespace {

// A skeleton holding every bone the thesis preset reads (a chain, in a scrambled order), with
// different dof subsets, and an extra bone ('rhand') the preset must ignore.
std::string thesis_asf() {
  std::string asf =
      ":units\n angle deg\n:root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n"
      " orientation 0 0 0\n:bonedata\n";
  std::vector<std::string> names = {"rhand", "lowerback", "upperback", "thorax", "lowerneck",
                                    "upperneck", "head", "lclavicle", "lhumerus", "lradius",
                                    "lwrist", "rclavicle", "rhumerus", "rradius", "rwrist",
                                    "lfemur", "ltibia", "lfoot", "rfemur", "rtibia", "rfoot"};
  std::string hierarchy = ":hierarchy\n begin\n";
  std::string parent = "root";
  for (size_t i = 0; i < names.size(); ++i) {
    const char* dofs = i % 3 == 0 ? "rx ry rz" : (i % 3 == 1 ? "rx" : "rz ry");
    asf += " begin\n name " + names[i] + "\n direction 0 1 0\n length 1\n axis 30 40 50 XYZ\n dof " +
           dofs + "\n end\n";
    hierarchy += " " + parent + " " + names[i] + "\n";
    parent = names[i];
  }
  return asf + hierarchy + " end\n";
}

Matrix3 thesis_rotation(const Bone& b, const double* deg) {
  // Each listed dof multiplied on the left, in dof order (written out, not via amc_rotation).
  Matrix3 R = Matrix3::Identity();
  for (size_t i = 0; i < b.dofs.size(); ++i) {
    if (b.dofs[i] == Dof::RX) R = Rx(deg[i]) * R;
    if (b.dofs[i] == Dof::RY) R = Ry(deg[i]) * R;
    if (b.dofs[i] == Dof::RZ) R = Rz(deg[i]) * R;
  }
  return R;
}

}  // namespace

TEST(ThesisPreset, SlotOrderIsTheReferenceOrder) {
  // ../shared/reference/README.md, "What the thesis's code actually computed".
  const std::vector<std::string> expected = {
      "ltibia", "root", "lfoot", "upperback", "rfoot", "head", "rradius", "rfemur", "lfemur",
      "lradius", "lwrist", "rtibia", "lowerneck", "thorax", "lclavicle", "rclavicle", "upperneck",
      "lowerback", "rhumerus", "lhumerus", "rwrist"};
  EXPECT_EQ(thesis_joint_names(), expected);
  EXPECT_EQ(kThesisSlots, 23);
}

TEST(ThesisPreset, SlotsHoldAmcAngleRotationsRightTranslatedToTheIdentity) {
  const Skeleton sk = parse_asf(thesis_asf(), "thesis.asf");
  // Three frames of pseudo-random degrees for every dof.
  std::string amc = ":FULLY-SPECIFIED\n:DEGREES\n";
  std::vector<std::vector<double>> deg(3);
  for (int f = 0; f < 3; ++f) {
    amc += std::to_string(f + 1) + "\n";
    for (const Bone& b : sk.bones) {
      amc += b.name;
      for (size_t i = 0; i < b.dofs.size(); ++i) {
        const double v = std::fmod(37.0 * (f + 1) * (deg[static_cast<size_t>(f)].size() + 3), 170.0) - 85.0;
        deg[static_cast<size_t>(f)].push_back(v);
        amc += " " + std::to_string(v);
      }
      amc += "\n";
    }
  }
  const Motion m = parse_amc(amc, "thesis.amc", sk);
  const curve::DiscreteCurve c = thesis_rotation_curve(sk, m, {0, 3});
  ASSERT_EQ(c.group(), (lie::ProductGroup{lie::GroupKind::SO3, 23}));
  ASSERT_EQ(c.size(), 3);
  const std::vector<int> offsets = dof_offsets(sk);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(c.point(k).rotation(0).isApprox(Matrix3::Identity(), 1e-15));
    EXPECT_TRUE(c.point(k).rotation(22).isApprox(Matrix3::Identity(), 1e-15));
    for (int slot = 1; slot <= 21; ++slot) {
      const int b = sk.bone_index(thesis_joint_names()[static_cast<size_t>(slot - 1)]);
      const Bone& bone = sk.bones[static_cast<size_t>(b)];
      // Root: only its rotational values (4-6 of its line) count; the others likewise.
      std::vector<double> rot_deg;
      for (size_t i = 0; i < bone.dofs.size(); ++i)
        if (is_rotation(bone.dofs[i])) {
          rot_deg.push_back(deg[static_cast<size_t>(k)][static_cast<size_t>(offsets[static_cast<size_t>(b)]) + i]);
        }
      Bone rot_only = bone;
      rot_only.dofs.clear();
      for (Dof d : bone.dofs)
        if (is_rotation(d)) rot_only.dofs.push_back(d);
      std::vector<double> rot0;
      for (size_t i = 0; i < bone.dofs.size(); ++i)
        if (is_rotation(bone.dofs[i]))
          rot0.push_back(deg[0][static_cast<size_t>(offsets[static_cast<size_t>(b)]) + i]);
      const Matrix3 expected =
          thesis_rotation(rot_only, rot_deg.data()) * thesis_rotation(rot_only, rot0.data()).transpose();
      EXPECT_TRUE(c.point(k).rotation(slot).isApprox(expected, 1e-12))
          << "frame " << k << " slot " << slot << " " << bone.name;
    }
  }
  // A skeleton lacking one of the thesis joints cannot build the preset.
  const Skeleton small = parse_asf(kAsf, "t.asf");
  const Motion sm = parse_amc(kAmc, "t.amc", small);
  EXPECT_THROW(thesis_rotation_curve(small, sm, {0, 4}), InvalidArgument);
}

TEST(MotionCurve, CmuClipGivesOrthonormalCurvesOfTheSkeletonsJointCount) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", amc);
  const Skeleton sk = parse_asf(asf, "16.asf");
  const Motion m = parse_amc(amc, "16_15.amc", sk);
  int rotating = 0;
  for (const Bone& b : sk.bones) {
    bool r = false;
    for (Dof d : b.dofs) r = r || is_rotation(d);
    rotating += r ? 1 : 0;
  }
  const curve::DiscreteCurve so3 = joint_rotation_curve(sk, m, {40, 170});
  EXPECT_EQ(so3.group().factors, rotating);
  EXPECT_EQ(so3.size(), 130);
  PoseCurveOptions opt;
  opt.length_scale = cmu_meters_per_unit(sk.units);
  const curve::DiscreteCurve se3 = joint_pose_curve(sk, m, {40, 170}, opt);
  EXPECT_EQ(se3.group().kind, lie::GroupKind::SE3);
  // The root factor of the SE(3) curve is the root's pose: same rotation as the SO(3) curve.
  for (int k = 0; k < se3.size(); ++k)
    EXPECT_TRUE(se3.point(k).rotation(0).isApprox(so3.point(k).rotation(0), 1e-14));
  const curve::DiscreteCurve thesis = thesis_rotation_curve(sk, m, {40, 170});
  EXPECT_EQ(thesis.group().factors, 23);
}
