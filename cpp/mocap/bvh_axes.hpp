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
#include <string>
#include <vector>

#include "mocap/bvh_clip.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// What the rest pose told: W of the rule above, and whether it could tell. When it could not (a
/// joint missing, or not within 35 degrees of an axis), W is the identity and `why` says why.
struct AxesDetection {
  Matrix3 W = Matrix3::Identity();
  bool found = false;
  std::string why;
};
AxesDetection detect_cmu_axes(const BvhClip& clip, const JointMapOverrides& joint_map = {});
AxesDetection detect_cmu_axes(const Skeleton& skeleton, const std::vector<Vector3>& rest_positions,
                              const JointMapOverrides& joint_map = {});

/// W of the rule above (the identity when the axes stay), `joint_map` the mapping file's overrides.
Matrix3 cmu_axes_change(const BvhClip& clip, const JointMapOverrides& joint_map = {});

/// The same for a BVH clip already in the Acclaim model (bvh_acclaim.hpp): its skeleton and the
/// rest-pose position of each bone (bvh_rest_positions of the clip it came from).
Matrix3 cmu_axes_change(const Skeleton& skeleton, const std::vector<Vector3>& rest_positions,
                        const JointMapOverrides& joint_map = {});

/// The clip in world axes W (a signed permutation matrix, det +1 or -1; InvalidArgument otherwise).
BvhClip with_world_axes(const BvhClip& clip, const Matrix3& W);

}  // namespace lieshape::mocap
