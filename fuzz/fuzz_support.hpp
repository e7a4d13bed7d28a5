#pragma once
// Shared by the fuzz targets: run the whole mocap pipeline on whatever parsed. Only lieshape's
// typed errors are acceptable outcomes; anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug libFuzzer reports.
#include "core/error.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/motion_curve.hpp"

namespace fuzz_support {

inline void exercise(const lieshape::mocap::Skeleton& sk, const lieshape::mocap::Motion* motion) {
  using namespace lieshape::mocap;
  try {
    (void)rest_pose(sk);
  } catch (const lieshape::Error&) {
  }
  if (motion == nullptr) return;
  const int frames = motion->frames() < 64 ? motion->frames() : 64;
  for (int f = 0; f < frames; ++f) {
    try {
      (void)forward_kinematics(sk, *motion, f);
    } catch (const lieshape::Error&) {
    }
  }
  if (frames < 2) return;
  const FrameRange range{0, frames};
  try {
    (void)joint_rotation_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
  try {
    (void)joint_pose_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
  try {
    (void)thesis_rotation_curve(sk, *motion, range);
  } catch (const lieshape::Error&) {
  }
}

}  // namespace fuzz_support
