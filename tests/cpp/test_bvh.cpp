// BVH: the parser's format variations, forward kinematics against hand-computed poses, Euler
// decomposition, and the ASF/AMC -> BVH -> Acclaim round trip on CMU clips (positions and local
// rotations to 1e-9).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "bvh_text.hpp"
#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/bvh_positions.hpp"
#include "mocap/bvh_writer.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/mirror.hpp"
#include "mocap/joint_mapping.hpp"
#include "test_asf_amc_data.hpp"

namespace {

using namespace lieshape;
using namespace lieshape::mocap;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const char* kTwoJoints =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "\tOFFSET 1 2 3\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "\tJOINT mixamorig:Left Leg\n"
    "\t{\n"
    "\t\tOFFSET 0 -1 0\n"
    "\t\tCHANNELS 3 Xrotation Yrotation Zrotation\n"
    "\t\tEnd Site\n"
    "\t\t{\n"
    "\t\t\tOFFSET 0 -2 0\n"
    "\t\t}\n"
    "\t}\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.04\n"
    "0 0 0 0 0 0 0 0 0\n"
    "10 0 0 90 0 0 90 0 0\n";

SkeletonMotion load(const std::string& text) { return acclaim_from_bvh(parse_bvh(text, "t.bvh")); }

// The first `frames` frames of a CMU clip written as BVH (CMU's names and axes) and parsed back.
BvhClip cmu_clip_as_bvh(const std::string& asf_text, const std::string& amc_text, int frames) {
  const Skeleton asf = parse_asf(asf_text, "16.asf");
  BvhWriteOptions o;
  o.range = {0, frames};
  return parse_bvh(write_bvh(asf, parse_amc(amc_text, "16_15.amc", asf), o), "y.bvh");
}

// Bone k's local rotation at frame f.
Matrix3 local_rotation_at(const SkeletonMotion& sm, int k, int f) {
  return local_rotation(sm.skeleton.bones[static_cast<size_t>(k)], sm.motion.frame(f).data() + sm.motion.offsets[static_cast<size_t>(k)]);
}

std::string replace_all(std::string s, const std::string& a, const std::string& b) {
  for (size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size())) s.replace(p, a.size(), b);
  return s;
}

TEST(Bvh, ParsesHierarchyChannelsAndFrameTime) {
  const BvhClip c = parse_bvh(kTwoJoints, "t.bvh");
  ASSERT_EQ(c.joints.size(), 2u);
  EXPECT_EQ(c.joints[0].name, "Hips");
  EXPECT_EQ(c.joints[1].name, "mixamorig:Left Leg");
  EXPECT_EQ(c.joints[1].parent, 0);
  EXPECT_EQ(c.joints[1].end_sites.size(), 1u);
  EXPECT_EQ(c.channels_per_frame(), 9);
  EXPECT_EQ(c.frame_count, 2);
  EXPECT_DOUBLE_EQ(c.frame_rate(), 25.0);
  EXPECT_EQ(c.values[9 + 6], 90.0);
}

// Frame counts: more than a recording may have (core/frame_rate.hpp) is refused at the Frames
// line, before any frame is read; a rest pose (Frames: 0) is a skeleton when only that is asked for.
TEST(Bvh, FrameCountLimitsAreCheckedAtTheFramesLine) {
  const std::string big = replace_all(kTwoJoints, "Frames: 2", "Frames: " + std::to_string(kMaxRecordingFrames + 1));
  try {
    parse_bvh(big, "t.bvh");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(std::string(e.what()).find("exceeds the limit of " + std::to_string(kMaxRecordingFrames)), std::string::npos) << e.what();
  }
  std::string rest = kTwoJoints;
  rest = rest.substr(0, rest.find("Frames: 2")) + "Frames: 0\nFrame Time: 0.04\n";
  EXPECT_THROW(parse_bvh(rest, "t.bvh"), ParseError);
  BvhLimits skeleton_only;
  skeleton_only.min_frames = 0;
  const SkeletonMotion sm = acclaim_from_bvh(parse_bvh(rest, "t.bvh", skeleton_only));
  EXPECT_EQ(sm.skeleton.bones.size(), 2u);
  EXPECT_EQ(sm.motion.frames(), 0);
}

TEST(Bvh, ForwardKinematicsMatchesHandComputedPose) {
  const SkeletonMotion sm = load(kTwoJoints);
  EXPECT_DOUBLE_EQ(sm.motion.frame_rate, 25.0);
  // Frame 0 (rest): root at its OFFSET, the leg 1 below, its end 2 further down.
  auto p0 = forward_kinematics(sm.skeleton, sm.motion, 0);
  EXPECT_NEAR((p0[0].start - Vector3(1, 2, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((p0[1].start - Vector3(1, 1, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((p0[1].end - Vector3(1, -1, 3)).norm(), 0, 1e-15);
  // Frame 1: root moved +10 in x and turned 90 deg about Z (maps -y to +x); the leg turned 90
  // deg about X (maps -y to -z) inside it: leg joint at (12,2,3), its end 2 along -z.
  auto p1 = forward_kinematics(sm.skeleton, sm.motion, 1);
  EXPECT_NEAR((p1[0].start - Vector3(11, 2, 3)).norm(), 0, 1e-14);
  EXPECT_NEAR((p1[1].start - Vector3(12, 2, 3)).norm(), 0, 1e-14);
  EXPECT_NEAR((p1[1].end - Vector3(12, 2, 1)).norm(), 0, 1e-14);
  const Matrix3 expected = rotation_about(Axis::Z, 90 * kDeg) * rotation_about(Axis::X, 90 * kDeg);
  EXPECT_NEAR((p1[1].rotation - expected).norm(), 0, 1e-15);
}

// Position channels that hold the whole translation, OFFSET included (bvh_positions.hpp), read
// as the additive file they equal: a joint below the root whose channels stay at its OFFSET.
// The root's channels do not tell (they are read additively in both files here).
TEST(Bvh, PositionChannelsHoldingTheOffsetAreRecognised) {
  std::string additive = replace_all(kTwoJoints, "\t\tCHANNELS 3 Xrotation Yrotation Zrotation",
                                     "\t\tCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation");
  additive = replace_all(additive, "0 0 0 0 0 0 0 0 0\n", "0 0 0 0 0 0 0.5 0 0 0 0 0\n");
  additive = replace_all(additive, "10 0 0 90 0 0 90 0 0\n", "10 0 0 90 0 0 0.5 0 0 90 0 0\n");
  // The same motion, the leg's channels holding OFFSET (0 -1 0) + value.
  std::string whole = replace_all(additive, "0 0 0 0 0 0 0.5 0 0 0 0 0\n", "0 0 0 0 0 0 0.5 -1 0 0 0 0\n");
  whole = replace_all(whole, "10 0 0 90 0 0 0.5 0 0 90 0 0\n", "10 0 0 90 0 0 0.5 -1 0 90 0 0\n");
  // A leg whose channels move is no evidence either way.
  const std::string moving = replace_all(whole, "10 0 0 90 0 0 0.5 -1 0 90 0 0\n", "10 0 0 90 0 0 0.5 -0.9 0 90 0 0\n");
  EXPECT_FALSE(position_channels_include_offset(parse_bvh(moving, "m.bvh")));
  const BvhClip a = parse_bvh(additive, "a.bvh"), w = parse_bvh(whole, "w.bvh");
  EXPECT_FALSE(position_channels_include_offset(a));
  EXPECT_TRUE(position_channels_include_offset(w));
  const SkeletonMotion sa = acclaim_from_bvh(a), sw = acclaim_from_bvh(w);
  BvhImportOptions as_written;
  as_written.detect_absolute_positions = false;
  const SkeletonMotion raw = acclaim_from_bvh(w, as_written);
  for (int f = 0; f < 2; ++f) {
    const auto pa = forward_kinematics(sa.skeleton, sa.motion, f), pw = forward_kinematics(sw.skeleton, sw.motion, f),
               pr = forward_kinematics(raw.skeleton, raw.motion, f);
    for (size_t k = 0; k < pa.size(); ++k) {
      EXPECT_NEAR((pa[k].start - pw[k].start).norm(), 0.0, 1e-14) << f << " " << k;
      EXPECT_NEAR((pa[k].end - pw[k].end).norm(), 0.0, 1e-14) << f << " " << k;
      if (k > 0) EXPECT_GT((pa[k].start - pr[k].start).norm(), 0.5) << f << " " << k;  // read additively: off by the OFFSET
    }
  }
}

TEST(Bvh, RotationChannelsComposeInTheOrderWritten) {
  // Zrotation Xrotation Yrotation (z, x, y) = Rz Rx Ry; the same angles listed XYZ = Rx Ry Rz.
  const std::string zxy = replace_all(kTwoJoints, "10 0 0 90 0 0 90 0 0", "0 0 0 30 40 50 0 0 0");
  const std::string xyz = replace_all(zxy, "Zrotation Xrotation Yrotation\n\tJOINT", "Xrotation Yrotation Zrotation\n\tJOINT");
  const Matrix3 Rz = rotation_about(Axis::Z, 30 * kDeg), Rx = rotation_about(Axis::X, 40 * kDeg),
                Ry = rotation_about(Axis::Y, 50 * kDeg);
  const SkeletonMotion a = load(zxy), b = load(xyz);
  EXPECT_NEAR((forward_kinematics(a.skeleton, a.motion, 1)[0].rotation - Rz * Rx * Ry).norm(), 0, 1e-15);
  const Matrix3 Rx30 = rotation_about(Axis::X, 30 * kDeg), Ry40 = rotation_about(Axis::Y, 40 * kDeg),
                Rz50 = rotation_about(Axis::Z, 50 * kDeg);
  EXPECT_NEAR((forward_kinematics(b.skeleton, b.motion, 1)[0].rotation - Rx30 * Ry40 * Rz50).norm(), 0, 1e-15);
}

TEST(Bvh, PositionChannelsOnANonRootJointAddToItsOffset) {
  std::string text = replace_all(kTwoJoints, "CHANNELS 3 Xrotation Yrotation Zrotation",
                                 "CHANNELS 6 Xrotation Zposition Yrotation Xposition Yposition Zrotation");
  text = replace_all(text, "10 0 0 90 0 0 90 0 0", "0 0 0 90 0 0 0 7 0 5 6 0");
  text = replace_all(text, "0 0 0 0 0 0 0 0 0\n", "0 0 0 0 0 0 0 0 0 0 0 0\n");
  const SkeletonMotion sm = load(text);
  // leg = root + Rz90 (offset + t) = (1,2,3) + Rz90 (5, 5, 7) = (1-5, 2+5, 3+7).
  const auto p = forward_kinematics(sm.skeleton, sm.motion, 1);
  EXPECT_NEAR((p[1].start - Vector3(-4, 7, 10)).norm(), 0, 1e-14);
}

TEST(Bvh, AcceptsCrlfTabsBomNoFinalNewlineAndInlineBraces) {
  const SkeletonMotion ref = load(kTwoJoints);
  std::string v = "\xEF\xBB\xBF" + replace_all(kTwoJoints, "\n", "\r\n");
  v = v.substr(0, v.size() - 2);  // no newline after the last frame
  v = replace_all(v, "ROOT Hips\r\n{", "ROOT Hips {");
  v = replace_all(v, "End Site\r\n\t\t{", "End Site {");
  v = replace_all(v, "Frames: 2", "frames:\t2");
  const SkeletonMotion got = load(v);
  EXPECT_EQ(got.skeleton.bones[1].name, "mixamorig:Left Leg");
  EXPECT_EQ(got.motion.values, ref.motion.values);
}

TEST(Bvh, EulerDecompositionRecomposesForEveryOrder) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  for (const char* o : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    AxisOrder order;
    ASSERT_TRUE(AxisOrder::parse(o, order));
    for (int t = 0; t < 200; ++t) {
      Vector3 angles(u(rng), u(rng), u(rng));
      if (t % 4 == 0) angles[static_cast<int>(order.second)] = (t % 8 == 0 ? 1 : -1) * 90 * kDeg;  // gimbal lock
      const Matrix3 R = compose_axis_rotations(order, angles);
      const Vector3 back = decompose_axis_rotations(order, R);
      EXPECT_NEAR((compose_axis_rotations(order, back) - R).norm(), 0, 1e-14) << o << " " << angles.transpose();
      EXPECT_LE(std::abs(back[static_cast<int>(order.second)]), 90 * kDeg + 1e-12);
    }
  }
}

// ASF/AMC -> BVH -> Acclaim: every bone's joint position and world rotation as the ASF's FK.
void expect_round_trip(const Skeleton& asf, const Motion& amc, const BvhWriteOptions& o, int frames) {
  const std::string text = write_bvh(asf, amc, o);
  const SkeletonMotion back = acclaim_from_bvh(parse_bvh(text, "rt.bvh"));
  const int extra = o.extra_root.empty() ? 0 : 1;
  ASSERT_EQ(back.skeleton.size(), asf.size() + extra);
  double worst = 0.0, worst_rot = 0.0;
  for (int f = 0, g = 0; f < frames; f += o.frame_step, ++g) {
    const auto a = forward_kinematics(asf, amc, f);
    const auto b = forward_kinematics(back.skeleton, back.motion, g);
    for (int k = 0; k < asf.size(); ++k) {
      const int kb = back.skeleton.find_bone(o.names.count(asf.bones[k].name) ? o.names.at(asf.bones[k].name) : asf.bones[k].name);
      ASSERT_GE(kb, 0) << asf.bones[k].name;
      worst = std::max(worst, (a[k].start - b[kb].start).norm() / std::max(1.0, a[k].start.norm()));
      worst_rot = std::max(worst_rot, (a[k].rotation - b[kb].rotation).norm());
      const Matrix3 La = local_rotation(asf.bones[k], amc.frame(f).data() + amc.offsets[k]);
      const Matrix3 Lb = local_rotation_at(back, kb, g);
      if (k > 0 || extra == 0) worst_rot = std::max(worst_rot, (La - Lb).norm());
    }
  }
  EXPECT_LT(worst, 1e-9) << o.rotation_order;
  EXPECT_LT(worst_rot, 1e-9) << o.rotation_order;
}

TEST(Bvh, CmuClipRoundTripsThroughBvhToWithin1e9) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", amc_text);
  const Skeleton asf = parse_asf(asf_text, "16.asf");
  const Motion amc = parse_amc(amc_text, "16_15.amc", asf);
  const int frames = std::min(amc.frames(), 240);
  BvhWriteOptions o;
  o.range = {0, frames};
  for (const char* order : {"ZYX", "ZXY", "YXZ", "XYZ"}) {
    o.rotation_order = order;
    expect_round_trip(asf, amc, o, frames);
  }
  o.position_channels_everywhere = true;
  o.extra_root = "Reference";
  o.frame_step = 4;
  o.newline = "\r\n";
  o.names = {{"lfemur", "mixamorig:LeftUpLeg"}, {"root", "Hips"}};
  expect_round_trip(asf, amc, o, frames);
}

// World axes (bvh_axes.hpp): a CMU clip written as BVH is in CMU's axes and read unchanged; the
// same clip in other axes (Z up, facing -Z, X up, ...) is read back into CMU's: every local
// rotation and world pose equal to the Y-up file's, to rounding.
TEST(Bvh, ClipsInOtherWorldAxesAreReadInCmusAxes) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", amc_text);
  const BvhClip clip = cmu_clip_as_bvh(asf_text, amc_text, 60);
  EXPECT_TRUE(cmu_axes_change(clip).isIdentity());
  const SkeletonMotion ref = acclaim_from_bvh(clip);
  const Matrix3 Rx90 = testutil::y_up_to_z_up();
  Matrix3 Ry180, Rz90;
  Ry180 << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // Y up -> -X up
  // Left-handed axes too (Unity's: x to the right; all three negated), told by the toes.
  const Matrix3 unity = Vector3(-1, 1, 1).asDiagonal(), negated = -Matrix3::Identity();
  for (const Matrix3& V : {Rx90, Ry180, Rz90, Matrix3(Rx90 * Rz90), Matrix3(Ry180 * Rx90), unity, Matrix3(Rx90 * unity), negated}) {
    const BvhClip turned = with_world_axes(clip, V);
    EXPECT_TRUE((cmu_axes_change(turned) * V).isIdentity()) << V;
    // Without the rule the curves differ (the distance of a Z-up copy was 0.79).
    BvhImportOptions as_is;
    as_is.cmu_axes = false;
    const SkeletonMotion raw = acclaim_from_bvh(turned, as_is);
    const SkeletonMotion back = acclaim_from_bvh(turned);
    double worst = 0.0, raw_worst = 0.0;
    for (int f = 0; f < 60; f += 7)
      for (int k = 0; k < back.skeleton.size(); ++k) {
        const Matrix3 La = local_rotation_at(ref, k, f), Lb = local_rotation_at(back, k, f), Lr = local_rotation_at(raw, k, f);
        worst = std::max(worst, (La - Lb).norm());
        raw_worst = std::max(raw_worst, (La - Lr).norm());
        const auto pa = forward_kinematics(ref.skeleton, ref.motion, f), pb = forward_kinematics(back.skeleton, back.motion, f);
        worst = std::max(worst, (pa[k].start - pb[k].start).norm() / std::max(1.0, pa[k].start.norm()));
      }
    EXPECT_LT(worst, 1e-12) << V;
    if (!V.isApprox(negated)) EXPECT_GT(raw_worst, 0.1) << V;  // -I L (-I)^T = L: only positions change
  }
  Matrix3 tilted = Matrix3::Identity();
  tilted(0, 1) = 0.5;
  EXPECT_THROW(with_world_axes(clip, tilted), InvalidArgument);
}

// A file whose joint names only a mapping file knows (j0, j1, ...): the built-in mapping finds
// no joint to read the axes from, so a Z-up copy stayed Z up even with --joint-map (0.79). The
// map finds them.
TEST(Bvh, WorldAxesAreFoundThroughTheJointMap) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", amc_text);
  BvhClip renamed = cmu_clip_as_bvh(asf_text, amc_text, 30);
  const SkeletonMotion ref = acclaim_from_bvh(renamed);
  JointMapOverrides map;
  for (size_t k = 0; k < renamed.joints.size(); ++k) {
    map[renamed.joints[k].name] = "j" + std::to_string(k);
    renamed.joints[k].name = "j" + std::to_string(k);
  }
  const Matrix3 Rx90 = testutil::y_up_to_z_up();
  const BvhClip zup = with_world_axes(renamed, Rx90);
  EXPECT_TRUE(cmu_axes_change(zup).isIdentity());  // nothing to read the axes from
  EXPECT_TRUE((cmu_axes_change(zup, map) * Rx90).isIdentity());
  // The Acclaim form's overload (the wasm clip's check) agrees, and a map that does not apply to
  // the skeleton (it names none of its joints) is not used.
  BvhImportOptions as_is;
  as_is.cmu_axes = false;
  EXPECT_TRUE((cmu_axes_change(acclaim_from_bvh(zup, as_is).skeleton, bvh_rest_positions(zup), map) * Rx90).isIdentity());
  EXPECT_TRUE(cmu_axes_change(zup, JointMapOverrides{{"root", std::string("Hips")}}).isIdentity());
  BvhImportOptions with_map;
  with_map.joint_map = map;
  const SkeletonMotion back = acclaim_from_bvh(zup, with_map);
  double worst = 0.0;
  for (int f = 0; f < 30; f += 7)
    for (int k = 0; k < back.skeleton.size(); ++k) {
      worst = std::max(worst, (local_rotation_at(ref, k, f) - local_rotation_at(back, k, f)).norm());
    }
  EXPECT_LT(worst, 1e-12);
}

// `clip` with a bind rotation B_j on every joint with three rotation channels, taking its +X to
// its first child's offset (LAFAN1's rig: every bone along its joint's +X, so the rest pose lies
// folded, head and feet on one side). Offsets become B_P^T o_j and local rotations B_P^T L_j B_j
// (the root's L_0 B_0): every frame's world positions stay the same.
BvhClip with_bind_rotations(const BvhClip& clip) {
  const size_t n = clip.joints.size();
  std::vector<Matrix3> B(n, Matrix3::Identity());
  std::vector<std::vector<size_t>> rotation_channels(n);
  for (size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = clip.joints[j];
    for (size_t c = 0; c < joint.channels.size(); ++c)
      if (is_rotation(joint.channels[c])) rotation_channels[j].push_back(c);
      else EXPECT_EQ(joint.parent, -1) << "only the root may translate here";
    if (joint.parent >= 0) B[j] = B[static_cast<size_t>(joint.parent)];
    if (rotation_channels[j].size() != 3) continue;
    for (size_t c = j + 1; c < n; ++c)
      if (clip.joints[c].parent == static_cast<int>(j) && clip.joints[c].offset.norm() > 0) {
        B[j] = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), clip.joints[c].offset).toRotationMatrix();
        break;
      }
  }
  BvhClip out = clip;
  for (size_t j = 0; j < n; ++j) {
    const int parent = clip.joints[j].parent;
    if (parent >= 0) out.joints[j].offset = B[static_cast<size_t>(parent)].transpose() * clip.joints[j].offset;
    for (Vector3& e : out.joints[j].end_sites) e = B[j].transpose() * e;
  }
  const auto per_frame = static_cast<size_t>(clip.channels_per_frame());
  for (int f = 0; f < clip.frame_count; ++f)
    for (size_t j = 0; j < n; ++j) {
      const std::vector<size_t>& rc = rotation_channels[j];
      if (rc.size() != 3) continue;
      const BvhJoint& joint = clip.joints[j];
      double* v = out.values.data() + static_cast<size_t>(f) * per_frame + static_cast<size_t>(clip.channel_offsets[j]);
      Matrix3 L = Matrix3::Identity();  // channels in the order written, each later one on the right
      for (size_t c : rc) L = L * rotation_about(channel_axis(joint.channels[c]), v[c] * kDeg);
      const int parent = joint.parent;
      const Matrix3 bound = (parent < 0 ? L : Matrix3(B[static_cast<size_t>(parent)].transpose() * L)) * B[j];
      const AxisOrder applied{channel_axis(joint.channels[rc[2]]), channel_axis(joint.channels[rc[1]]),
                              channel_axis(joint.channels[rc[0]])};
      const Vector3 angles = decompose_axis_rotations(applied, bound);
      for (size_t c : rc) v[c] = angles[static_cast<int>(channel_axis(joint.channels[c]))] / kDeg;
    }
  return out;
}

// LAFAN1's rest pose does not stand: read as it lies, up came out as +X and heading removal turned
// about a horizontal axis (yawed copies 0.39 apart). Its up is now read from its frames' poses:
// the Y-up file is read as it is, a Z-up copy is turned upright, and every frame's world pose
// equals the standing rig's.
TEST(Bvh, ARestPoseThatDoesNotStandIsReadFromTheFramesPoses) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf_text);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_15.amc", amc_text);
  const BvhClip clip = cmu_clip_as_bvh(asf_text, amc_text, 40);
  const BvhClip folded = with_bind_rotations(clip);
  BvhImportOptions as_is;
  as_is.cmu_axes = false;
  const SkeletonMotion ref = acclaim_from_bvh(clip), raw = acclaim_from_bvh(folded, as_is);
  const AxesDetection rest = detect_cmu_axes(raw.skeleton, bvh_rest_positions(folded));
  EXPECT_FALSE(rest.found);
  EXPECT_FALSE(rest.upright) << rest.why;
  EXPECT_TRUE(detect_cmu_axes(clip).upright);

  const Matrix3 V = testutil::y_up_to_z_up();
  for (const Matrix3& world : {Matrix3(Matrix3::Identity()), V}) {
    const BvhClip file = with_world_axes(folded, world);
    const AxesDetection axes = detect_cmu_axes(file);
    EXPECT_TRUE(axes.found && axes.from_pose) << axes.why;
    EXPECT_TRUE((axes.W * world).isIdentity()) << axes.W;
    const SkeletonMotion back = acclaim_from_bvh(file);
    double worst = 0.0;
    for (int f = 0; f < 40; f += 3) {
      const auto pa = forward_kinematics(ref.skeleton, ref.motion, f), pb = forward_kinematics(back.skeleton, back.motion, f);
      for (size_t k = 0; k < pa.size(); ++k) worst = std::max(worst, (pa[k].start - pb[k].start).norm());
    }
    EXPECT_LT(worst, 1e-9) << world;
  }
}

// LAFAN1's rig, small: six channels on every joint holding the whole translation, every bone
// along its joint's +X (the rest pose lies folded, legs and spine along +X), the root's Zrotation 90
// standing it up in a Y-up world, its sides apart along Z. Two frames.
std::string lafan_like_bvh() {
  struct Joint {
    std::string name, offset;
    std::vector<Joint> children;
  };
  const auto chain = [](const std::vector<std::pair<std::string, std::string>>& links) {
    Joint first{links[0].first, links[0].second, {}};
    Joint* at = &first;
    for (size_t i = 1; i < links.size(); ++i) {
      at->children.push_back({links[i].first, links[i].second, {}});
      at = &at->children.back();
    }
    return first;
  };
  Joint spine2{"Spine2", "13 0 0", {chain({{"Neck", "24 0 0"}, {"Head", "9 0 0"}})}};
  Joint hips{"Hips", "0 0 0", {}};
  for (const auto& [side, z] : {std::pair{"Left", "10.5"}, {"Right", "-10.5"}}) {
    const std::string s = side, lateral = z[0] == '-' ? "-3" : "3";
    hips.children.push_back(chain({{s + "UpLeg", "0.1 1.9 " + std::string(z)}, {s + "Leg", "43.5 0 0"}, {s + "Foot", "42.4 0 0"}, {s + "Toe", "17.3 0 0"}}));
    spine2.children.push_back(chain({{s + "Shoulder", "19 1 " + lateral}, {s + "Arm", "12 0 0"}, {s + "ForeArm", "28 0 0"}, {s + "Hand", "24 0 0"}}));
  }
  hips.children.push_back({"Spine", "6.9 -2.6 0", {{"Spine1", "12 0 0", {spine2}}}});
  const std::string six = "CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n";
  std::string text = "HIERARCHY\n", frames[2];
  const std::function<void(const Joint&, bool)> write = [&](const Joint& j, bool root) {
    text += (root ? "ROOT " : "JOINT ") + j.name + "\n{\nOFFSET " + j.offset + "\n" + six;
    for (int f = 0; f < 2; ++f) {  // the channels hold the offset (LAFAN1's), then Z Y X angles
      const bool up_leg = j.name.find("UpLeg") != std::string::npos, foot = j.name.find("Foot") != std::string::npos;
      const std::string rotation = root     ? (f == 0 ? "90 0 0" : "92 3 1")
                                   : up_leg ? (f == 0 ? "180 0 0" : j.name[0] == 'L' ? "170 5 0" : "185 0 2")
                                   : foot   ? (f == 0 ? "90 0 0" : "80 0 0")
                                            : (f == 0 ? "0 0 0" : "3 1 0");
      frames[f] += (root ? (f == 0 ? "0 90 0" : "1 90 0.5") : j.offset) + " " + rotation + " ";
    }
    for (const Joint& c : j.children) write(c, false);
    if (j.children.empty()) text += "End Site\n{\nOFFSET 5 0 0\n}\n";
    text += "}\n";
  };
  write(hips, true);
  return text + "MOTION\nFrames: 2\nFrame Time: 0.033333\n" + frames[0] + "\n" + frames[1] + "\n";
}

// Its world axes come from its frames (Y up: left as they are), and its mirror plane from its
// rest pose with the joints at their offsets: in rest_pose(skeleton) (every dof 0) a joint's
// offset, held in its translation dofs, was lost, both femurs ended at the same point, and the
// default log-signature refused every LAFAN1 file ("lie apart along (-1e-5, -4.2e-5, 1.1e-5)").
TEST(Bvh, LafanRigsKeepTheirAxesAndMirrorAcrossTheirSides) {
  const BvhClip clip = parse_bvh(lafan_like_bvh(), "lafan.bvh");
  const AxesDetection axes = detect_cmu_axes(clip);
  EXPECT_TRUE(axes.found && axes.from_pose) << axes.why;
  EXPECT_TRUE(axes.W.isIdentity()) << axes.W;
  const SkeletonMotion sm = acclaim_from_bvh(clip);
  const JointMapping m = match_joints(sm.skeleton);
  const int l = m.bone("lfemur"), r = m.bone("rfemur");
  ASSERT_TRUE(l >= 0 && r >= 0);
  const auto rest = rest_pose(sm.skeleton, sm.motion), zero = rest_pose(sm.skeleton);
  EXPECT_NEAR((rest[static_cast<size_t>(l)].end - rest[static_cast<size_t>(r)].end - Vector3(0, 0, 21)).norm(), 0, 1e-12);
  EXPECT_LT((zero[static_cast<size_t>(l)].end - zero[static_cast<size_t>(r)].end).norm(), 1e-12);  // the old reading
  EXPECT_EQ(mirror_axis(sm.skeleton, sm.motion, m, "lafan.bvh"), 2);
  // Frame 0's pose stands: the head above the hips, the feet below.
  const auto pose = forward_kinematics(sm.skeleton, sm.motion, 0);
  const Vector3 hips = pose[0].start, head = pose[static_cast<size_t>(m.bone("head"))].start;
  EXPECT_GT((head - hips).normalized().y(), 0.99);
  EXPECT_LT((pose[static_cast<size_t>(m.bone("ltibia"))].end - hips).normalized().y(), -0.99);
}

TEST(Bvh, WriterStatesFrameRateAndDecimation) {
  const SkeletonMotion sm = load(kTwoJoints);
  BvhWriteOptions o;
  o.frame_rate = 120;
  o.frame_step = 4;
  const BvhClip c = parse_bvh(write_bvh(sm.skeleton, sm.motion, o), "w.bvh");
  EXPECT_NEAR(c.frame_rate(), 30.0, 1e-12);
  EXPECT_EQ(c.frame_count, 1);
}

}  // namespace
