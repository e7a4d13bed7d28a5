#pragma once
/// \file bvh_acclaim.hpp
/// A BVH clip as an Acclaim skeleton + motion (skeleton.hpp, motion.hpp), exactly: forward
/// kinematics (forward_kinematics.hpp), every curve builder (motion_curve.hpp), the joint
/// mapping and the viewer then work on BVH files unchanged.
///
/// The model (conventions of both sides: bvh_clip.hpp, forward_kinematics.hpp):
///  - BVH joint j becomes bone j (same name, parent, order; bones[0] is the BVH root, keeping its
///    name). Its axis C = I, since BVH rest frames are world-aligned, so the local rotation
///    C M C^{-1} = M = the joint's channel rotation L_j.
///  - Dofs: the rotation channels in REVERSE order (BVH `Zrotation Xrotation Yrotation` is
///    L = Rz Rx Ry; the Acclaim list "ry rx rz" gives the same M), then `tx ty tz` when the
///    joint needs a translation (see below). Values in radians / file length units.
///  - Direction and length: towards the joint's first child joint, or else its first End Site
///    (none: length 0), so the bone is drawn to where its (first) child attaches.
///  - Translations t_j (the Acclaim tx ty tz, given in the parent's rotated frame) hold
///    offset_j - length_p direction_p + position channels: zero, and left out, for a joint that
///    sits at its parent's end without position channels. The root: root_position = its OFFSET,
///    t_0 = its position channels.
///  - units.length = 0.0254 / metres per unit (so cmu_meters_per_unit() reports it); angle deg.
///  - Motion::frame_rate = 1 / Frame Time.
///  - World axes: CMU's (bvh_axes.hpp), unless options.cmu_axes is false: a Z-up file is read
///    turned upright, as if written in CMU's axes.
///  - Position channels that hold the OFFSET too (bvh_positions.hpp) are read as such, unless
///    options.detect_absolute_positions is false.
#include "mocap/bvh_axes.hpp"
#include "mocap/bvh_clip.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

struct BvhImportOptions {
  /// Metres per BVH length unit; 0 = guess_meters_per_unit().
  double meters_per_unit = 0.0;
  /// Read the clip in CMU's world axes (bvh_axes.hpp: Y up, left +X), as detected from its rest pose.
  bool cmu_axes = true;
  /// A mapping file's overrides (joint_mapping.hpp), used to find the joints the axes are detected
  /// from when it applies to the skeleton: a file whose joint names only the mapping file knows.
  JointMapOverrides joint_map;
  /// Detect position channels that hold the whole translation (bvh_positions.hpp) and read them so.
  bool detect_absolute_positions = true;
};

/// A skeleton and its motion.
struct SkeletonMotion {
  Skeleton skeleton;
  Motion motion;
};

/// The clip in the Acclaim model (see file comment).
SkeletonMotion acclaim_from_bvh(const BvhClip& clip, const BvhImportOptions& options = {});

/// Metres per unit for a skeleton whose rest pose is `height` units tall (largest extent of its
/// joints and end sites along any axis): the first of metre, centimetre, millimetre, inch, and
/// the CMU ASF unit (0.0254 / 0.45 m) that makes it 1.0..2.5 m tall; otherwise 1.75 / height.
/// The viewer's scale and pose curves' positions depend on it (study::StudyOptions::pose_length_scale).
double guess_meters_per_unit(double height);

/// Each joint's rest-pose position (all channels 0: the sum of the OFFSETs from the root's).
std::vector<Vector3> bvh_rest_positions(const BvhClip& clip);

/// The world axes of a BVH file (bvh_axes.hpp's rule): from its rest pose, or, when that does
/// not stand, from the poses of up to 64 of its frames, evenly spaced (detect_cmu_up).
AxesDetection detect_cmu_axes(const BvhClip& clip, const JointMapOverrides& joint_map = {});
/// The same rule on a clip already in the Acclaim model and each bone's rest-pose position (the
/// wasm clip's check that a later joint map reads the axes as its load did).
AxesDetection detect_cmu_axes(const Skeleton& skeleton, const Motion& motion, const std::vector<Vector3>& rest_positions,
                              const JointMapOverrides& joint_map = {});
/// W of detect_cmu_axes (the identity when the axes stay).
Matrix3 cmu_axes_change(const BvhClip& clip, const JointMapOverrides& joint_map = {});

/// The rest-pose height used by guess_meters_per_unit.
double bvh_rest_height(const BvhClip& clip);

}  // namespace lieshape::mocap
