// The same CMU clips as ASF/AMC and as BVH (exported by mocap/bvh_writer in every variant of
// bvh_variants.hpp, read back without any hand-written mapping) give the same default-preset
// distance matrices to 1e-9 relative, alone and mixed with AMC rows in one study (issue 12,
// items 2, 3 and 6; the full 35-clip check is scripts/bvh-real-data-check.sh).
#include <gtest/gtest.h>

#include <cstdio>

#include "bvh_text.hpp"
#include "bvh_variants.hpp"
#include "core/error.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/manifest.hpp"
#include "study/motion_search.hpp"
#include "study/motion_study.hpp"
#include "test_asf_amc_data.hpp"

namespace {

using namespace lieshape;

struct Clips {
  std::vector<study::MotionSource> amc;
  std::vector<std::pair<mocap::Skeleton, mocap::Motion>> parsed;
};

// Rows 1, 6, 20, 33 of thesis_motions.tsv: four labels.
bool load(Clips& c) {
  std::string manifest;
  if (!mocap_test::read_file(mocap_test::shared_path("data/cmu/thesis_motions.tsv"), manifest)) return false;
  const auto entries = mocap::parse_manifest(manifest, "thesis_motions.tsv");
  for (size_t row : {0u, 5u, 19u, 32u}) {
    const auto& e = entries.at(row);
    std::string asf, amc;
    if (!mocap_test::read_file(mocap_test::shared_path("data/cmu/" + e.asf), asf) ||
        !mocap_test::read_file(mocap_test::shared_path("data/cmu/" + e.amc), amc))
      return false;
    c.amc.push_back({e.name(), e.label, e.asf, asf, e.amc, amc, e.range});
    mocap::Skeleton sk = mocap::parse_asf(asf, e.asf);
    mocap::Motion m = mocap::parse_amc(amc, e.amc, sk);
    c.parsed.emplace_back(std::move(sk), std::move(m));
  }
  return true;
}

// The clip's frame range written as a BVH of its own (frames then start at 0).
study::MotionSource as_bvh(const Clips& c, size_t i, mocap::BvhWriteOptions o) {
  const study::MotionSource& s = c.amc[i];
  o.range = s.range;
  const std::string name = s.name.substr(0, s.name.size() - 4) + ".bvh";
  return {name, s.label, "-", "", name, mocap::write_bvh(c.parsed[i].first, c.parsed[i].second, o), {0, s.range.size()}};
}

double relative_difference(const RowMatrix& a, const RowMatrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
}

#define LOAD_CLIPS(c)                                                                              \
  Clips c;                                                                                         \
  if (!load(c)) {                                                                                  \
    if (mocap_test::data_required()) FAIL() << "LIESHAPE_REQUIRE_DATA=1 but the CMU clips are missing"; \
    GTEST_SKIP() << "shared CMU data not available";                                               \
  }

TEST(BvhStudy, EveryExportVariantGivesTheAmcDistanceMatrices) {
  LOAD_CLIPS(c);
  for (const study::Method method : {study::Method::Dp, study::Method::LogSignature}) {
    const study::StudyOptions o = study::preset("default", method);
    // With the preset's mirror (the log-signature's): the BVH skeletons' mirrors agree too.
    const RowMatrix ref = study::motion_distance_matrix(c.amc, o);
    std::vector<bvh_variants::Variant> variants = bvh_variants::variants();
#ifdef LIESHAPE_UNDER_SANITIZER
    variants.resize(2);
#endif
    for (const auto& v : variants) {
      std::vector<study::MotionSource> bvh;
      for (size_t i = 0; i < c.amc.size(); ++i) bvh.push_back(as_bvh(c, i, v.options));
      const RowMatrix got = study::motion_distance_matrix(bvh, o);
      EXPECT_LT(relative_difference(ref, got), 1e-9) << v.name << (method == study::Method::Dp ? " dp" : " logsig");
    }
  }
}

TEST(BvhStudy, MixedAmcAndBvhRowsGiveTheAmcMatrix) {
  LOAD_CLIPS(c);
  const study::StudyOptions o = study::preset("default", study::Method::Dp);
  const RowMatrix ref = study::distance_matrix(study::build_curves(c.amc, o), o);
  std::vector<study::MotionSource> mixed = c.amc;
  mixed[1] = as_bvh(c, 1, bvh_variants::variants()[2].options);
  mixed[3] = as_bvh(c, 3, bvh_variants::variants()[3].options);
  EXPECT_LT(relative_difference(ref, study::distance_matrix(study::build_curves(mixed, o), o)), 1e-9);
  // Pose curves (SE(3), world positions in metres) agree too.
  study::StudyOptions poses = o;
  poses.curves = study::CurveKind::JointPoses;
  poses.unit_length = false;
  poses.dp.dp.depth = 3;
  const RowMatrix pref = study::distance_matrix(study::build_curves(c.amc, poses), poses);
  EXPECT_LT(relative_difference(pref, study::distance_matrix(study::build_curves(mixed, poses), poses)), 1e-9);
}

// Pose curves are in metres by default, each file by its own unit: the same clips written in CMU's
// unit, in metres and in centimetres give one matrix (in file units the cm and m copies of a clip
// were 0.68 apart, farther than a different motion).
TEST(BvhStudy, PoseCurvesOfClipsInCentimetresAndMetresAgree) {
  LOAD_CLIPS(c);
  study::StudyOptions poses = study::preset("default", study::Method::Dp);
  poses.curves = study::CurveKind::JointPoses;
  poses.unit_length = false;
  poses.dp.dp.depth = 3;
  const RowMatrix ref = study::distance_matrix(study::build_curves(c.amc, poses), poses);
  for (const double metres_per_unit : {1.0, 0.01}) {
    mocap::BvhWriteOptions o;
    o.length_scale = 0.0254 / 0.45 / metres_per_unit;  // CMU's unit -> metres or centimetres
    std::vector<study::MotionSource> bvh;
    for (size_t i = 0; i < c.amc.size(); ++i) bvh.push_back(as_bvh(c, i, o));
    EXPECT_LT(relative_difference(ref, study::distance_matrix(study::build_curves(bvh, poses), poses)), 1e-9)
        << metres_per_unit;
    if (metres_per_unit == 1.0) continue;
    study::StudyOptions file_units = poses;
    file_units.pose_length_scale = 1.0;  // the old default: the centimetre files' positions 100 times larger
    EXPECT_GT(relative_difference(ref, study::distance_matrix(study::build_curves(bvh, file_units), file_units)), 1e-3);
  }
}

// A mapping file written for the BVH export applies to the skeletons that have its joints: the
// CMU ASF rows keep their own mapping (it used to fail on them: "the skeleton has no such joint").
TEST(BvhStudy, AJointMapAppliesToTheSkeletonsThatHaveItsJoints) {
  LOAD_CLIPS(c);
  study::StudyOptions o = study::preset("default", study::Method::Dp);
  const RowMatrix ref = study::distance_matrix(study::build_curves(c.amc, o), o);
  std::vector<study::MotionSource> mixed = c.amc;
  mixed[1] = as_bvh(c, 1, bvh_variants::variants()[2].options);  // mixamo names
  // Left and right thighs as the export names them, written out by hand.
  o.joint_map = mocap::parse_joint_map("lfemur\tmixamorig:LeftUpLeg\nrfemur\tmixamorig:RightUpLeg\n", "map.tsv");
  EXPECT_LT(relative_difference(ref, study::distance_matrix(study::build_curves(mixed, o), o)), 1e-9);
  // Inside a skeleton it applies to, a joint it lacks is still an error naming the clip.
  o.joint_map = mocap::parse_joint_map("lfemur\tmixamorig:LeftUpLeg\nrfemur\tmixamorig:RightThigh\n", "map.tsv");
  try {
    study::build_curves(mixed, o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("mixamorig:RightThigh"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(mixed[1].amc_file), std::string::npos) << e.what();
  }
  // A file naming no joint of any clip (a map for another skeleton, or all typos) is refused.
  o.joint_map = mocap::parse_joint_map("lfemur\tthigh.L\n", "map.tsv");
  try {
    study::build_curves(mixed, o);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("names no joint of any clip's skeleton"), std::string::npos) << e.what();
  }
}

// A Z-up file whose joint names only the mapping file knows (j0, j1, ...): the map also finds
// the joints its world axes are read from (bvh_axes.hpp). Without that the file stayed Z up and
// its row was 0.79 from the clip's own.
TEST(BvhStudy, AJointMapAlsoFindsTheWorldAxes) {
  LOAD_CLIPS(c);
  study::StudyOptions o = study::preset("default", study::Method::Dp);
  const RowMatrix ref = study::distance_matrix(study::build_curves(c.amc, o), o);
  mocap::BvhWriteOptions w;
  std::string map;
  const mocap::Skeleton& sk = c.parsed[1].first;
  for (int k = 0; k < sk.size(); ++k) {
    w.names[sk.bones[static_cast<size_t>(k)].name] = "j" + std::to_string(k);
    map += sk.bones[static_cast<size_t>(k)].name + "\tj" + std::to_string(k) + "\n";
  }
  std::vector<study::MotionSource> mixed = c.amc;
  mixed[1] = as_bvh(c, 1, w);
  mixed[1].amc_text =
      testutil::bvh_text(mocap::with_world_axes(mocap::parse_bvh(mixed[1].amc_text, "y.bvh"), testutil::y_up_to_z_up()));
  o.joint_map = mocap::parse_joint_map(map, "map.tsv");
  EXPECT_LT(relative_difference(ref, study::distance_matrix(study::build_curves(mixed, o), o)), 1e-9);
  // search --joint-map: part of the AMC clip is found in the mapped Z-up file, to the frame.
  study::MotionSource part = c.amc[1];
  part.range = {part.range.start + 20, part.range.start + 100};
  const study::RecordingMatches found = study::search_recording(study::search_query(part, o), mixed[1], o, 1);
  ASSERT_TRUE(found.error.empty()) << found.error;
  ASSERT_EQ(found.windows.size(), 1u);
  EXPECT_EQ(found.windows[0].start, 20);
  EXPECT_EQ(found.windows[0].end, 100);
  EXPECT_LT(found.windows[0].distance, 1e-9);
}

TEST(BvhStudy, ThesisPresetAndAllJointsModeOnMixedSkeletonsAreClearErrors) {
  LOAD_CLIPS(c);
  std::vector<study::MotionSource> mixed = c.amc;
  mixed[1] = as_bvh(c, 1, bvh_variants::variants()[2].options);
  try {
    study::build_curves(mixed, study::preset("thesis", study::Method::Dp));
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(mixed[1].amc_file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--preset default"), std::string::npos) << e.what();
  }
  study::StudyOptions all = study::preset("default", study::Method::Dp);
  all.joints.clear();
  // Every joint of one shared skeleton: fine for one subject's AMC clips ...
  std::vector<study::MotionSource> same{c.amc[0], c.amc[1]};
  EXPECT_EQ(study::build_curves(same, all).size(), 2u);
  // ... an error naming the file when the skeletons differ.
  EXPECT_THROW(study::build_curves(mixed, all), InvalidArgument);
}

TEST(BvhStudy, MissingJointsNameTheFileAndAvailableModeNarrowsTheSet) {
  LOAD_CLIPS(c);
  std::vector<study::MotionSource> mixed = c.amc;
  mixed[2] = as_bvh(c, 2, bvh_variants::variants()[2].options);
  study::StudyOptions d = study::preset("default", study::Method::LogSignature);
  d.joint_map["upperneck"] = std::nullopt;  // "not in this skeleton", as a user mapping file says
  d.joint_map["ltibia"] = std::nullopt;
  try {
    study::build_curves(mixed, d);
    FAIL();
  } catch (const InvalidArgument& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(mixed[0].amc_file), std::string::npos) << w;
    EXPECT_NE(w.find("ltibia, upperneck"), std::string::npos) << w;
  }
  d.joints_available = true;
  // The preset's log-signature is mirror invariant: rtibia goes with ltibia, or no clip's mirror
  // would be defined ("joint 'rtibia' is selected but its mirror partner 'ltibia' is not").
  ASSERT_TRUE(d.mirror);
  const auto curves = study::build_curves(mixed, d);
  EXPECT_EQ(curves[0].group().factors, 18);
  const auto mirrored = study::build_mirrored_curves(mixed, d);
  EXPECT_EQ(mirrored[2].group().factors, 18);
  // The mirror-invariant matrix: each entry the smaller of the plain and the mirrored one.
  const RowMatrix inv = study::motion_distance_matrix(mixed, d);
  study::StudyOptions plain = d;
  plain.mirror = false;
  const RowMatrix without = study::distance_matrix(curves, plain);
  EXPECT_TRUE(inv.allFinite());
  EXPECT_TRUE((inv.array() <= without.array() + 1e-12).all());
  d.mirror = false;
  EXPECT_EQ(study::build_curves(mixed, d)[0].group().factors, 19);
}

TEST(BvhStudy, AClipDecimatedTo30HzGivesNearlyTheSameDistances) {
  // Issue 12 item 5: one clip of the study replaced by its BVH at 30 Hz (every 4th frame; the
  // file's Frame Time says 30 Hz). The resolution policy reads the durations, so the 30 Hz clip is
  // compared at the same sample count as its 120 Hz original (geodesic upsampling at the default
  // 120 samples per second; at 30 samples per second the 120 Hz clips are resampled instead).
  LOAD_CLIPS(c);
  for (double rate : {120.0, 30.0}) {
    study::StudyOptions o = study::preset("default", study::Method::Dp);
    o.dp.resolution.samples_per_second = rate;
    std::vector<double> seconds;
    const auto ref_curves = study::build_curves(c.amc, o, &seconds);
    const RowMatrix ref = study::distance_matrix(ref_curves, o, {}, {}, seconds);
    std::vector<study::MotionSource> mixed = c.amc;
    mocap::BvhWriteOptions w;
    w.frame_step = 4;
    mixed[1] = as_bvh(c, 1, w);
    mixed[1].range = {0, (c.amc[1].range.size() - 1) / 4 + 1};
    std::vector<double> mixed_seconds;
    const auto curves = study::build_curves(mixed, o, &mixed_seconds);
    EXPECT_EQ(curves[1].size(), mixed[1].range.size());
    EXPECT_NEAR(mixed_seconds[1], seconds[1], 4.0 / 120.0);  // the decimated clip ends up to 3 frames early
    const RowMatrix got = study::distance_matrix(curves, o, {}, {}, mixed_seconds);
    const double d = relative_difference(ref, got);
    std::printf("30 Hz copy among 120 Hz clips, %g samples per second: max relative difference %.3g\n", rate, d);
    // Measured 4.7e-3 at 120 and 1.9e-2 at 30 samples per second (unit SRVT length is taken on
    // each clip's own samples, and decimation drops the 120 Hz jitter from the copy's SRVT).
    EXPECT_LT(d, 0.05);
    // The copy stays nearer to its 120 Hz original than to any other clip.
    std::vector<study::MotionSource> pair = c.amc;
    pair.push_back(mixed[1]);
    std::vector<double> pair_seconds;
    const auto pc = study::build_curves(pair, o, &pair_seconds);
    const RowMatrix D = study::distance_matrix(pc, o, {}, {}, pair_seconds);
    for (int j = 0; j < 4; ++j)
      if (j != 1) EXPECT_LT(D(1, 4), D(j, 4)) << j;
  }
}

}  // namespace
