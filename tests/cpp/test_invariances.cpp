// Invariances a user expects of the motion-study distances (issue 11, item 2), each checked on a
// transformed copy of a real CMU clip built from its text (tests/cpp/amc_transforms.hpp): the
// clip is compared with its copy and with another clip of the same class (the scale of a real
// difference). Each invariance is an option (or a property of the curves) and each test also
// checks that the copy is NOT close without it, so the test can fail.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "file_text.hpp"
#include "align/subsequence_search.hpp"
#include "amc_transforms.hpp"
#include "core/error.hpp"
#include "curve/discrete_curve.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/heading.hpp"
#include "mocap/mirror.hpp"
#include "study/motion_study.hpp"
#include "test_support.hpp"

using namespace lieshape;

namespace {

using lieshape::testutil::slurp;

// The frames [start, end) of an AMC, renumbered from 1.
testutil::AmcText window(const std::string& text, int start, int end) {
  testutil::AmcText amc = testutil::read_amc_text(text);
  amc.frames = {amc.frames.begin() + start, amc.frames.begin() + end};
  return amc;
}

struct Clips {
  std::string asf;
  testutil::AmcText clip, other;  // 16_05 [90, 220) and 16_06 [200, 330), both Forward Jump
  mocap::Skeleton skeleton;
};

bool load(Clips& c) {
  const std::string dir = std::string(LIESHAPE_SHARED_DIR) + "/data/cmu/subjects/16/";
  if (!std::filesystem::exists(dir + "16_05.amc")) return false;
  c.asf = slurp(dir + "16.asf");
  c.clip = window(slurp(dir + "16_05.amc"), 90, 220);
  c.other = window(slurp(dir + "16_06.amc"), 200, 330);
  c.skeleton = mocap::parse_asf(c.asf, "16.asf");
  return true;
}

study::MotionSource source(const std::string& name, const std::string& asf, const testutil::AmcText& amc) {
  return {name, "Forward Jump", "16.asf", asf, name, testutil::write_amc_text(amc),
          {0, static_cast<int>(amc.frames.size())}};
}

// D(clip, copy) / D(clip, other clip).
double relative_distance(const Clips& c, const study::MotionSource& copy, const study::StudyOptions& o) {
  const std::vector<study::MotionSource> s = {source("16_05.amc", c.asf, c.clip), copy,
                                              source("16_06.amc", c.asf, c.other)};
  const RowMatrix D = study::motion_distance_matrix(s, o);
  EXPECT_GT(D(0, 2), 0.0);
  return D(0, 1) / D(0, 2);
}

#define LOAD_CLIPS(c)                                                                        \
  Clips c;                                                                                   \
  if (!load(c)) {                                                                            \
    if (testutil::data_required()) FAIL() << "CMU subject 16 missing (LIESHAPE_REQUIRE_DATA=1)"; \
    GTEST_SKIP() << "CMU subject 16 not found under " LIESHAPE_SHARED_DIR;                   \
  }

}  // namespace

TEST(Invariances, HeadingAnyYawWithTheOption) {
  LOAD_CLIPS(c);
  for (const char* method : {"dp", "logsig"}) {
    study::StudyOptions o = study::preset("default", study::parse_method(method));
    // The default preset (version 2) removes the heading of the first frame.
    EXPECT_EQ(o.heading, mocap::Heading::RemoveInitial) << method;
    EXPECT_LE(relative_distance(c, source("turned.amc", c.asf, testutil::turn_root(c.clip, 1.1)), o), 1e-9) << method;
    for (double yaw : {0.3, 1.7, -2.9, M_PI}) {
      const study::MotionSource turned = source("turned.amc", c.asf, testutil::turn_root(c.clip, yaw));
      o.heading = mocap::Heading::Keep;
      const double without = relative_distance(c, turned, o);
      o.heading = mocap::Heading::RemoveInitial;
      const double with = relative_distance(c, turned, o);
      o.heading = mocap::Heading::RemovePerFrame;
      const double per_frame = relative_distance(c, turned, o);
      std::printf("%s yaw %.2f: relative distance to the turned copy %.3g without, %.3g initial, %.3g per-frame\n",
                  method, yaw, without, with, per_frame);
      EXPECT_LE(with, 1e-9) << method << " yaw " << yaw;
      EXPECT_LE(per_frame, 1e-9) << method << " yaw " << yaw;
      EXPECT_GT(without, 1e-2) << method << " yaw " << yaw << ": the root's heading should matter without the option";
    }
  }
}

TEST(Invariances, HeadingOfSe3PosesWithTheOption) {
  LOAD_CLIPS(c);
  study::StudyOptions o = study::preset("default", study::Method::Dp);
  o.curves = study::CurveKind::JointPoses;
  o.pose_length_scale = 0.0254 / 0.45;
  o.heading = mocap::Heading::Keep;
  const study::MotionSource turned = source("turned.amc", c.asf, testutil::turn_root(c.clip, 2.2));
  const double without = relative_distance(c, turned, o);
  o.heading = mocap::Heading::RemoveInitial;
  const double with = relative_distance(c, turned, o);
  std::printf("SE(3) poses: relative distance to the turned copy %.3g without, %.3g with heading removal\n",
              without, with);
  EXPECT_LE(with, 1e-9);
  EXPECT_GT(without, 1e-2);
}

TEST(Invariances, MirrorWithTheOption) {
  LOAD_CLIPS(c);
  const testutil::AmcText mirrored = testutil::mirror_amc(c.clip, c.skeleton);
  // The reflection formula of mirror.hpp against the mirrored file itself.
  {
    study::StudyOptions o = study::preset("default", study::Method::Dp);
    const auto a = study::build_mirrored_curves({source("16_05.amc", c.asf, c.clip)}, o);
    const auto b = study::build_curves({source("mirror.amc", c.asf, mirrored)}, o);
    double worst = 0.0;
    for (int k = 0; k < a[0].size(); ++k)
      for (int i = 0; i < a[0].group().factors; ++i)
        worst = std::max(worst, (a[0].point(k).rotation(i) - b[0].point(k).rotation(i)).cwiseAbs().maxCoeff());
    EXPECT_LE(worst, 1e-9) << "mirror_curve of the clip differs from the curve of the mirrored AMC";
  }
  // The default preset (version 3): the log-signature is mirror invariant, the DP is not.
  EXPECT_FALSE(study::preset("default", study::Method::Dp).mirror);
  EXPECT_TRUE(study::preset("default", study::Method::LogSignature).mirror);
  EXPECT_FALSE(study::preset("thesis", study::Method::LogSignature).mirror);
  EXPECT_LE(relative_distance(c, source("mirror.amc", c.asf, mirrored), study::preset("default", study::Method::LogSignature)), 1e-9);
  for (const char* method : {"dp", "logsig"}) {
    study::StudyOptions o = study::preset("default", study::parse_method(method));
    o.heading = mocap::Heading::RemoveInitial;
    o.mirror = false;
    const study::MotionSource copy = source("mirror.amc", c.asf, mirrored);
    const double without = relative_distance(c, copy, o);
    o.mirror = true;
    const double with = relative_distance(c, copy, o);
    std::printf("%s: relative distance to the mirrored copy %.3g without, %.3g with the mirror option\n", method,
                without, with);
    EXPECT_LE(with, 1e-9) << method;
    EXPECT_GT(without, 1e-2) << method;
  }
  // A joint list with one side only cannot be mirrored.
  study::StudyOptions o = study::preset("default", study::Method::Dp);
  o.mirror = true;
  o.joints = {"root", "lfemur"};
  try {
    study::motion_distance_matrix({source("16_05.amc", c.asf, c.clip), source("16_06.amc", c.asf, c.other)}, o);
    ADD_FAILURE() << "expected an error for lfemur without rfemur";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("rfemur"), std::string::npos) << e.what();
  }
}

// The skeleton turned by `R` as a whole: every bone's rest direction and axis frame C.
static mocap::Skeleton turned_skeleton(mocap::Skeleton s, const Eigen::Matrix3d& R) {
  for (mocap::Bone& b : s.bones) {
    b.direction = R * b.direction;
    b.axis_rotation = R * b.axis_rotation;
  }
  s.root_position = R * s.root_position;
  return s;
}

// mirror.hpp: the reflection is across the plane between the skeleton's sides, found from its
// rest pose. A skeleton turned by 90 degrees about Y has its sides apart along Z; its local
// rotations are R L R^T, and the mirror of its curve must be R (P_x L P_x) R^T, i.e. the same
// motion mirrored. Sides apart along Y (turned about Z) or along no axis are refused.
TEST(Invariances, MirrorAcrossTheSkeletonsOwnSidePlane) {
  LOAD_CLIPS(c);
  const mocap::Motion motion = mocap::parse_amc(testutil::write_amc_text(c.clip), "16_05.amc", c.skeleton);
  const mocap::FrameRange range{0, motion.frames()};
  study::StudyOptions o = study::preset("default", study::Method::Dp);
  o.heading = mocap::Heading::Keep;
  o.unit_length = false;
  EXPECT_EQ(mocap::mirror_axis(c.skeleton, motion, mocap::match_joints(c.skeleton), "16.asf"), 0);
  const Eigen::Matrix3d Ry = mocap::yaw_rotation(M_PI / 2);
  const mocap::Skeleton side_z = turned_skeleton(c.skeleton, Ry);
  EXPECT_EQ(mocap::mirror_axis(side_z, motion, mocap::match_joints(side_z), "turned.asf"), 2);
  const curve::DiscreteCurve m = study::study_curve(c.skeleton, motion, range, o, "16_05.amc", true);
  const curve::DiscreteCurve mz = study::study_curve(side_z, motion, range, o, "turned.amc", true);
  const curve::DiscreteCurve plain = study::study_curve(side_z, motion, range, o, "turned.amc", false);
  double worst = 0.0, moved = 0.0;
  for (int k = 0; k < m.size(); ++k)
    for (int i = 0; i < m.group().factors; ++i) {
      worst = std::max(worst, (mz.point(k).rotation(i) - Ry * m.point(k).rotation(i) * Ry.transpose()).cwiseAbs().maxCoeff());
      moved = std::max(moved, (mz.point(k).rotation(i) - plain.point(k).rotation(i)).cwiseAbs().maxCoeff());
    }
  EXPECT_LE(worst, 1e-12) << "the mirror of the turned skeleton is not the turned mirror";
  EXPECT_GT(moved, 0.1) << "the mirrored curve should differ from the curve";
  // Sides apart along the vertical, or diagonally: refused, naming the file and the bones.
  for (const Eigen::Matrix3d& R : {Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                           Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()))}) {
    const mocap::Skeleton bad = turned_skeleton(c.skeleton, R);
    try {
      study::study_curve(bad, motion, range, o, "tilted.amc", true);
      ADD_FAILURE() << "expected the mirror to be refused";
    } catch (const InvalidArgument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("tilted.amc"), std::string::npos) << what;
      EXPECT_NE(what.find("lhipjoint"), std::string::npos) << what;
      EXPECT_NE(what.find("along X or Z"), std::string::npos) << what;
    }
    EXPECT_NO_THROW(study::study_curve(bad, motion, range, o, "tilted.amc", false));
  }
}

TEST(Invariances, SubjectSizeOfRotationCurves) {
  LOAD_CLIPS(c);
  const std::string big = testutil::scale_asf_lengths(c.asf, 1.37);
  ASSERT_NE(big, c.asf);
  const study::MotionSource copy{"big.amc", "Forward Jump", "big.asf", big, "big.amc", testutil::write_amc_text(c.clip),
                                 {0, static_cast<int>(c.clip.frames.size())}};
  for (const char* method : {"dp", "logsig"}) {
    const study::StudyOptions o = study::preset("default", study::parse_method(method));
    const double d = relative_distance(c, copy, o);
    std::printf("%s: relative distance to the copy with bone lengths x1.37: %.3g\n", method, d);
    EXPECT_LE(d, 1e-12) << method;
  }
  // World poses do depend on the size (so the test above could fail).
  study::StudyOptions poses = study::preset("default", study::Method::Dp);
  poses.curves = study::CurveKind::JointPoses;
  poses.pose_length_scale = 0.0254 / 0.45;
  poses.unit_length = false;
  EXPECT_GT(relative_distance(c, copy, poses), 1e-2);
}

TEST(Invariances, SpeedByTheDpAlignment) {
  LOAD_CLIPS(c);
  const int n = static_cast<int>(c.clip.frames.size());  // 130
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  // 2x the frame rate: the same motion, every frame kept and one interpolated between each pair.
  const double d2 = relative_distance(c, source("resampled.amc", c.asf, testutil::resample_amc(c.clip, 2 * n - 1)), o);
  // 0.5x: every other frame. Measured 0.45 of the distance to the other jump: the frame-to-frame
  // jitter of the 120 Hz recording is part of its SRVT and is lost at half the rate (the DP
  // aligns speed, not sampling noise) -- so the copy is only nearer to the clip than another clip
  // of its class is.
  const double d05 = relative_distance(c, source("resampled.amc", c.asf, testutil::resample_amc(c.clip, (n + 1) / 2)), o);
  std::printf("DP: relative distance to the clip at 2x the frame rate %.3g, at 0.5x %.3g\n", d2, d05);
  // Measured 3.0e-3 (below 1e-3 before the resolution policy): both are now compared at the copy's 259
  // samples, the clip's added samples by geodesic interpolation of the joint rotations, the copy's
  // by interpolation of the AMC angles.
  EXPECT_LE(d2, 1e-2);
  EXPECT_LT(d05, 0.6);
  // A non-uniform change of speed: the first half at half speed (2x the frames), the second at
  // double speed (every other frame). The unaligned d_P* sees it; the DP removes most of it.
  testutil::AmcText first = c.clip, second = c.clip;
  first.frames = {c.clip.frames.begin(), c.clip.frames.begin() + n / 2 + 1};
  second.frames = {c.clip.frames.begin() + n / 2, c.clip.frames.end()};
  testutil::AmcText warped = testutil::resample_amc(first, n + 1);
  const testutil::AmcText fast = testutil::resample_amc(second, n / 4 + 1);
  warped.frames.insert(warped.frames.end(), fast.frames.begin() + 1, fast.frames.end());
  const study::MotionSource copy = source("warped.amc", c.asf, warped);
  const auto curves = study::build_curves({source("16_05.amc", c.asf, c.clip), copy}, o);
  const align::Alignment a = align::align_dp(curves[0], curves[1], o.dp);
  std::printf("DP on a non-uniform speed change: d = %.4f aligned, %.4f unaligned (d_P*)\n", a.distance,
              a.unaligned_distance);
  EXPECT_LE(a.distance, 0.2 * a.unaligned_distance);
  EXPECT_LT(relative_distance(c, copy, o), 0.5);
}

// mocap::heading_frame_curve, the subsequence search's view of a curve (heading.hpp): a copy
// turned about the vertical (and moved, for poses) gives the same curve; its segment logs are the
// original's seen from the root's heading frame g_k of each segment's first sample; cutting a
// window commutes with it up to a constant right factor; with a constant heading it is the
// initial removal.
namespace {

lie::ProductElement moved(const lie::ProductElement& x, const Eigen::Matrix3d& Y, const Eigen::Vector3d& t, int root) {
  lie::ProductElement y = x;
  const bool poses = x.group().kind == lie::GroupKind::SE3;
  for (int i = 0; i < x.group().factors; ++i) {
    if (!poses && i != root) continue;
    y.rotation(i) = Y * x.rotation(i);
    if (poses) y.translation(i) = Y * x.translation(i) + t;
  }
  return y;
}

curve::DiscreteCurve moved(const curve::DiscreteCurve& c, double yaw, const Eigen::Vector3d& t, int root) {
  std::vector<lie::ProductElement> pts;
  for (const auto& x : c.points()) pts.push_back(moved(x, mocap::yaw_rotation(yaw), t, root));
  return curve::DiscreteCurve(c.group(), c.grid(), std::move(pts));
}

double max_abs(const RowMatrix& m) { return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(HeadingFrameCurve, ATurnedCopyGivesTheSameCurve) {
  std::mt19937_64 rng(71);
  for (const lie::GroupKind kind : {lie::GroupKind::SO3, lie::GroupKind::SE3}) {
    const lie::ProductGroup g{kind, 3};
    const int root = 1;
    const curve::DiscreteCurve c = testutil::random_curve(rng, g, 60, nullptr, 4.0);
    const RowMatrix xi = curve::segment_logs(mocap::heading_frame_curve(c, root));
    for (double yaw : {0.4, -2.3, M_PI}) {
      const Eigen::Vector3d t = kind == lie::GroupKind::SE3 ? Eigen::Vector3d(0.7, 0.0, -1.9) : Eigen::Vector3d::Zero();
      const curve::DiscreteCurve copy = moved(c, yaw, t, root);
      const RowMatrix turned = curve::segment_logs(mocap::heading_frame_curve(copy, root));
      EXPECT_LE(max_abs(turned - xi), 1e-12) << lie::to_string(kind) << " yaw " << yaw;
      // The copy's own segment logs differ (the view is what makes them equal).
      EXPECT_GT(max_abs(curve::segment_logs(copy) - curve::segment_logs(c)), 1e-2) << lie::to_string(kind);
    }
  }
}

TEST(HeadingFrameCurve, SegmentLogsAreSeenFromEachSamplesHeadingFrame) {
  std::mt19937_64 rng(72);
  const lie::ProductGroup g{lie::GroupKind::SO3, 3};
  const int root = 2;
  const curve::DiscreteCurve c = testutil::random_curve(rng, g, 40, nullptr, 5.0);
  const RowMatrix xi = curve::segment_logs(c), view = curve::segment_logs(mocap::heading_frame_curve(c, root));
  for (int k = 0; k < c.segments(); ++k) {
    const Eigen::Matrix3d Y = mocap::yaw_rotation(mocap::heading_angle(c.point(k).rotation(root)));
    // Ad_{Y^T} w = Y^T w on so(3); the vertical component (the turn) is kept; other factors unchanged.
    const Eigen::Vector3d w = xi.row(k).segment<3>(3 * root).transpose();
    const Eigen::Vector3d want = Y.transpose() * w;
    EXPECT_LE((view.row(k).segment<3>(3 * root).transpose() - want).norm(), 1e-12) << k;
    EXPECT_NEAR(view(k, 3 * root + 1), w.y(), 1e-12) << k;
    EXPECT_LE((view.row(k).head<6>() - xi.row(k).head<6>()).norm(), 1e-12) << k;
  }
  // A window of the view is the view of the window (up to a constant right factor: same logs).
  const RowMatrix of_window = curve::segment_logs(mocap::heading_frame_curve(align::cut_window(c, 11, 31), root));
  const RowMatrix window_of = curve::segment_logs(align::cut_window(mocap::heading_frame_curve(c, root), 11, 31));
  EXPECT_LE(max_abs(of_window - window_of), 1e-12);
}

TEST(HeadingFrameCurve, IsTheInitialRemovalWhereTheHeadingIsConstant) {
  // The root only tilts (heading_angle(Y(a) R_x(t)) = a): a constant heading.
  std::mt19937_64 rng(73);
  const lie::ProductGroup g{lie::GroupKind::SO3, 2};
  const curve::DiscreteCurve other = testutil::random_curve(rng, g, 30, nullptr, 3.0);
  std::vector<lie::ProductElement> pts;
  for (int k = 0; k < 30; ++k) {
    lie::ProductElement x = other.point(k);
    x.rotation(0) = mocap::yaw_rotation(1.2) * mocap::rotation_about(mocap::Axis::X, 0.03 * k + 0.4 * std::sin(0.2 * k));
    pts.push_back(x);
  }
  const curve::DiscreteCurve c(g, other.grid(), std::move(pts));
  const curve::DiscreteCurve view = mocap::heading_frame_curve(c, 0);
  const curve::DiscreteCurve initial = mocap::remove_heading(c, 0, mocap::Heading::RemoveInitial);
  for (int k = 0; k < c.size(); ++k)
    for (int i = 0; i < 2; ++i) EXPECT_LE((view.point(k).rotation(i) - initial.point(k).rotation(i)).norm(), 1e-12) << k;
  EXPECT_THROW(mocap::heading_frame_curve(c, 2), InvalidArgument);
}
