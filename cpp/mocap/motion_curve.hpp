#pragma once
/// \file motion_curve.hpp
/// Curves in SO(3)^n and SE(3)^n built from a parsed motion, one sample per frame of a frame
/// range, on the uniform grid s_k = k / (frames - 1).
///
/// Frame ranges are zero-based and end-exclusive: FrameRange{40, 170} uses frames 40..169
/// (AMC frame numbers 41..170 in a CMU file), i.e. the thesis code's `frames[40:170]`.
///
/// Three builders:
///  - joint_rotation_curve (default convention, SO(3)^n): factor i is joint i's LOCAL rotation
///    L = C M C^{-1} (forward_kinematics.hpp) — its rotation relative to its parent expressed in
///    the skeleton's rest frame, so it does not depend on how the ASF chose each bone's axis
///    frame. For the root this is its global orientation. Default joints: every bone with at
///    least one rotational dof, root included, in ASF order. Option `AmcAngles` uses M instead.
///  - thesis_rotation_curve (the `thesis` preset, SO(3)^23): exactly what the thesis's code built
///    (see ../shared/reference/README.md): slot 0 and 22 identity, slots 1..21 the joints of
///    thesis_joint_names() holding M only (no ASF axis; dof order, each later dof multiplied on
///    the left: rx ry rz -> Rz Ry Rx; the root from its rotational values), and every slot
///    right-translated to start at the identity.
///    Distances: the thesis's DP distance at depth 1 equals
///    srvt::d_P_star(a, b, {PerFactor, AlgebraMetric::frobenius(), zero_tolerance 1e-6}) / sqrt(2)
///    (its SRVT divides by sqrt(||eta||_F) but its L2 norm is Euclidean on the vee coordinates,
///    while lieshape keeps q in Frobenius-weighted coordinates); checked against
///    ../shared/reference/thesis/dp_depth1.csv in tests/cpp/test_motion_curve_thesis.cpp.
///  - joint_pose_curve (SE(3)^n): factor i is joint i's world pose (R_k, S_k) from forward
///    kinematics (rotation and the position of the joint it rotates about), positions scaled by
///    `length_scale`.
#include <string>
#include <vector>

#include "curve/discrete_curve.hpp"
#include "mocap/forward_kinematics.hpp"
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// Zero-based, end-exclusive frame range [start, end).
struct FrameRange {
  int start = 0;
  int end = 0;
  int size() const { return end - start; }
  /// {0, 0}, the default: "the whole file" where a range is given before the file is read
  /// (study::MotionSource, mocap::ManifestEntry); never a valid range of frames itself.
  bool whole_file() const { return start == 0 && end == 0; }
};

/// Throws InvalidArgument unless 0 <= start, start + 2 <= end <= frames (a curve needs two
/// samples); `what` names the caller.
void check_frame_range(const FrameRange& range, int frames, const std::string& what);

/// The whole motion, [0, frames).
inline FrameRange all_frames(const Motion& motion) { return {0, motion.frames()}; }

enum class JointRotation {
  Local,      ///< C M C^{-1} (default)
  AmcAngles,  ///< M, the AMC angles alone
};

struct RotationCurveOptions {
  std::vector<std::string> joints;  ///< empty: default_curve_joints(skeleton)
  JointRotation rotation = JointRotation::Local;
};

struct PoseCurveOptions {
  std::vector<std::string> joints;  ///< empty: default_curve_joints(skeleton)
  double length_scale = 1.0;        ///< see FkOptions
};

/// Names of the bones with at least one rotational dof, root first, then ASF order.
std::vector<std::string> default_curve_joints(const Skeleton& skeleton);

/// The 21 joints of the thesis's slots 1..21, in slot order.
const std::vector<std::string>& thesis_joint_names();
/// Number of rotation slots per frame in the thesis preset (23).
constexpr int kThesisSlots = 23;
/// The joint of each of the thesis's 23 slots: "" (slot 0, the identity), thesis_joint_names(),
/// "" (slot 22, the identity).
std::vector<std::string> thesis_slot_joints();

curve::DiscreteCurve joint_rotation_curve(const Skeleton& skeleton, const Motion& motion,
                                          const FrameRange& range,
                                          const RotationCurveOptions& options = {});

curve::DiscreteCurve thesis_rotation_curve(const Skeleton& skeleton, const Motion& motion,
                                           const FrameRange& range);

curve::DiscreteCurve joint_pose_curve(const Skeleton& skeleton, const Motion& motion,
                                      const FrameRange& range, const PoseCurveOptions& options = {});

}  // namespace lieshape::mocap
