#pragma once
/// \file bvh_axes.hpp
/// BVH files come in any world axes: Y up (CMU's conversions, Mixamo, MotionBuilder), Z up
/// (Blender or 3ds Max without axis conversion), facing +Z or -Z or +X. Joint rotation curves
/// depend on them -- a world frame turned by W turns every local rotation L into W L W^T -- so a
/// Z-up copy of a clip was 0.79 from the clip itself (farther than another subject's walk).
///
/// The rule: a BVH clip is read in CMU's axes (ASF conventions: +Y up, the skeleton's left along
/// +X, facing +Z) when its rest pose says which of its axes are which:
///  - up: from the root to the head (else upper neck, lower neck, thorax), left: from the right hip
///    to the left hip (femur, else hip joint, else humerus), taking the joints the mapping
///    (joint_mapping.hpp: built-in names and structure, and the user's mapping file when one is
///    given and applies to the skeleton, mapping_applies) finds;
///  - each snapped to the nearest signed coordinate axis when within 35 degrees of it (left after
///    removing its component along up). Otherwise, or when a joint is missing, the axes stay.
///  - forward: from a foot to its toes (snapped the same way, after removing up and left) says
///    whether the file's axes are right- or left-handed (Unity's, a mirrored export); without
///    toes they are taken to be right-handed.
/// The change W is then a signed permutation of the axes (det +1, or -1 for left-handed axes),
/// applied exactly: offsets and end sites become W o, and a channel along axis i becomes the
/// channel along axis pi(i) with its values times s_i, where W e_i = s_i e_pi(i); a rotation
/// channel's values are also times det W, since W R_i(a) W^T = R_pi(i)(s_i det(W) a). So every
/// local rotation becomes W L W^T (a rotation for either sign of det W) and every position W p.
/// A clip already in CMU's axes is left untouched (bit for bit).
///
/// A pose stands when its feet (the mapping's feet, else its shins; when found) lie more than 120
/// degrees from its head, seen from its root. A rest pose that does not stand says nothing about
/// the world's axes: LAFAN1's has every bone along its joint's +X, the frames' root rotation
/// standing the body up in a Y-up world, and read as it lies, up came out as +X and heading
/// removal turned about a horizontal axis (yawed copies 0.39 apart instead of 1e-10). Such a
/// file's up is read from the poses of its frames instead (detect_cmu_up below).
#include <string>
#include <vector>

#include "mocap/bvh_clip.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// What the rest pose (or the frames' poses) told: W of the rule above, and whether it could
/// tell. When it could not (a joint missing, or not within 35 degrees of an axis), W is the
/// identity and `why` says why; `upright` is false when the pose looked at does not stand.
struct AxesDetection {
  Matrix3 W = Matrix3::Identity();
  bool found = false;
  std::string why;
  bool upright = true;
  bool from_pose = false;  ///< W came from the frames' poses (detect_cmu_up), not the rest pose
};

/// The rule on a skeleton in the Acclaim model (bvh_acclaim.hpp) and each bone's position in the
/// pose looked at (bvh_rest_positions of the clip it came from). A BVH file's whole rule, with the
/// fallback below: detect_cmu_axes(const BvhClip&) in bvh_acclaim.hpp.
AxesDetection detect_cmu_axes(const Skeleton& skeleton, const std::vector<Vector3>& rest_positions,
                              const JointMapOverrides& joint_map = {});

/// W of detect_cmu_axes (the identity when the axes stay), `joint_map` the mapping file's overrides.
Matrix3 cmu_axes_change(const Skeleton& skeleton, const std::vector<Vector3>& rest_positions,
                        const JointMapOverrides& joint_map = {});

/// The fallback for a rest pose that does not stand: the up axis that the root-to-head direction
/// snaps to in more than half of `poses` (each bone's position in one frame), counting only poses
/// that stand. W then takes that axis to +Y and keeps the other two in order (the first to +X,
/// the second's sign making W a rotation): left and forward change with the heading from frame to
/// frame, so they are not read. A file already Y-up is left untouched.
AxesDetection detect_cmu_up(const Skeleton& skeleton, const std::vector<std::vector<Vector3>>& poses,
                            const JointMapOverrides& joint_map = {});

/// The clip in world axes W (a signed permutation matrix, det +1 or -1; InvalidArgument otherwise).
BvhClip with_world_axes(const BvhClip& clip, const Matrix3& W);

}  // namespace lieshape::mocap
