// libFuzzer target: parse_bvh on arbitrary bytes, then its Acclaim model, the joint mapping, the
// mapped curves of the thesis's joints (when the matcher finds them), forward kinematics and every
// curve builder (fuzz_support.hpp), and the writers back to BVH and ASF/AMC.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "mocap/acclaim_writer.hpp"
#include "mocap/bvh_acclaim.hpp"
#include "mocap/bvh_parser.hpp"
#include "mocap/bvh_writer.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/mapped_curve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lieshape::mocap;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  BvhLimits limits;
  limits.max_frames = 4096;
  limits.max_joints = 256;
  limits.max_depth = 64;
  BvhClip clip;
  try {
    clip = parse_bvh(text, "fuzz.bvh", limits);
  } catch (const lieshape::ParseError&) {
    return 0;
  }
  SkeletonMotion sm;
  try {
    sm = acclaim_from_bvh(clip);
  } catch (const lieshape::Error&) {
    return 0;
  }
  fuzz_support::exercise(sm.skeleton, &sm.motion);
  try {
    const JointMapping m = match_joints(sm.skeleton);
    (void)describe_mapping(m, sm.skeleton);
    if (sm.motion.frames() >= 2) {
      const MappedJoints j = resolve_mapped_joints(sm.skeleton, m, thesis_joint_names(), "fuzz.bvh");
      (void)mapped_rotation_curve(sm.skeleton, sm.motion, {0, 2}, j);
      (void)mapped_pose_curve(sm.skeleton, sm.motion, {0, 2}, j);
    }
  } catch (const lieshape::Error&) {
  }
  try {
    BvhWriteOptions o;
    o.range = {0, sm.motion.frames() < 8 ? sm.motion.frames() : 8};
    (void)parse_bvh(write_bvh(sm.skeleton, sm.motion, o), "again.bvh");
  } catch (const lieshape::Error&) {
  }
  try {
    (void)write_asf(sm.skeleton);
    (void)write_amc(sm.skeleton, sm.motion);
  } catch (const lieshape::Error&) {
  }
  return 0;
}
