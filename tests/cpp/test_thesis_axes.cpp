// The thesis preset takes skeletons with CMU's bone axes only (mocap/thesis_axes.hpp): its slots
// hold the raw AMC angles, so an ASF/AMC written back by `lieshape convert` (every axis 0) read
// as another motion (16_05 was 4.40 from its own round trip under the thesis preset, 3.81 from
// another jump). Such a clip is refused naming the clip and the joint; every CMU ASF passes.
#include <gtest/gtest.h>

#include <functional>

#include "core/error.hpp"
#include "mocap/acclaim_writer.hpp"
#include "mocap/amc_parser.hpp"
#include "mocap/asf_parser.hpp"
#include "mocap/bvh_writer.hpp"
#include "mocap/clip_source.hpp"
#include "mocap/thesis_axes.hpp"
#include "study/motion_study.hpp"
#include "test_asf_amc_data.hpp"

using namespace lieshape;

namespace {

std::string thrown(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

// 16.asf with ltibia's `axis 0 0 20 XYZ` replaced by `axis 0 0 <z> XYZ`.
std::string with_ltibia_axis(const std::string& asf, const std::string& z) {
  const size_t at = asf.find("name ltibia");
  const size_t axis = asf.find("axis", at);
  const size_t end = asf.find('\n', axis);
  return asf.substr(0, axis) + "axis 0 0 " + z + " XYZ" + asf.substr(end);
}

}  // namespace

TEST(ThesisAxes, EveryCmuSubjectsSkeletonHasCmusAxes) {
  for (const char* subject : {"02", "13", "14", "15", "16", "17", "35"}) {
    const std::string rel = std::string("data/cmu/subjects/") + subject + "/" + subject + ".asf";
    MOCAP_SHARED_TEXT(rel, asf);
    EXPECT_EQ(thrown([&] { mocap::check_thesis_axes(mocap::parse_asf(asf, rel)); }), "") << rel;
  }
}

TEST(ThesisAxes, AnAxisBeyondTheToleranceIsAnotherConvention) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf);
  // 0.03 degrees (5.2e-4 rad) is within kThesisAxisTolerance (1e-3 rad), 0.2 degrees is not.
  EXPECT_EQ(thrown([&] { mocap::check_thesis_axes(mocap::parse_asf(with_ltibia_axis(asf, "20.03"), "a.asf")); }), "");
  const std::string e =
      thrown([&] { mocap::check_thesis_axes(mocap::parse_asf(with_ltibia_axis(asf, "20.2"), "a.asf")); });
  EXPECT_NE(e.find("joint 'ltibia' has axis 0 0 20.2 XYZ, CMU's 0 0 20 XYZ (1 of the 21 joints differ"),
            std::string::npos)
      << e;
}

TEST(ThesisAxes, TheThesisPresetRefusesAClipConvertedBackToAsfAmc) {
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16.asf", asf);
  MOCAP_SHARED_TEXT("data/cmu/subjects/16/16_05.amc", amc);
  const study::MotionSource original{"16_05.amc", "Jump", "16.asf", asf, "16_05.amc", amc, {90, 220}};
  // AMC -> BVH -> ASF/AMC, as `lieshape convert` twice: the bone axes are all 0 now.
  const mocap::Skeleton sk = mocap::parse_asf(asf, "16.asf");
  const mocap::Motion m = mocap::parse_amc(amc, "16_05.amc", sk);
  mocap::BvhWriteOptions bo;
  bo.range = {90, 220};
  const mocap::SkeletonMotion back = mocap::parse_clip("", "", mocap::write_bvh(sk, m, bo), "rt.bvh");
  const study::MotionSource round_trip{"rt.amc", "Jump", "rt.asf", mocap::write_asf(back.skeleton, "rt"), "rt.amc",
                                       mocap::write_amc(back.skeleton, back.motion), {0, 0}};
  // The same motion: the default preset's joint-local rotations do not depend on the axes.
  const study::StudyOptions d = study::preset("default", study::Method::Dp);
  EXPECT_LT(study::motion_distance_matrix({original, round_trip}, d)(0, 1), 1e-9);
  // Under the thesis preset it is refused, naming the clip, the first joint and the advice.
  const study::StudyOptions t = study::preset("thesis", study::Method::Dp);
  const std::string e = thrown([&] { study::build_curves({original, round_trip}, t); });
  EXPECT_NE(e.find("clip rt.amc (all frames): the thesis preset holds the raw AMC angles"), std::string::npos) << e;
  EXPECT_NE(e.find("joint 'ltibia' has axis 0 0 0 XYZ, CMU's 0 0 20 XYZ (12 of the 21 joints differ"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("use --preset default"), std::string::npos) << e;
  // The original alone is taken as before.
  EXPECT_EQ(study::build_curves({original}, t).size(), 1u);
}
