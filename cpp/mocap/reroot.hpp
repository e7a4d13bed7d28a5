#pragma once
/// \file reroot.hpp
/// A skeleton re-rooted at one of its bones: the joints above it are folded into it. An ASF has
/// one root, written `:root` and named "root" (acclaim_writer.hpp), and the joint mapping maps
/// the canonical root onto that name. A BVH from Blender, Unreal or Mixamo often has a joint
/// above the hips (an armature or reference joint), which the BVH's mapping skips: its canonical
/// root is the hips, with the world rotation of the hips as its factor (mapped_curve.hpp). So
/// `convert` re-roots such a clip at its mapped root before writing ASF/AMC, and the written
/// clip maps, and measures, as the BVH does.
///
/// The new root r keeps every world pose (forward_kinematics.hpp; s = 1):
///  - root_position = 0; dofs tx ty tz rx ry rz; t_0 = S_r (its joint position), M_0 = R_r (its
///    world rotation, decomposed in dof order "rx ry rz": M = Rz Ry Rx); axis C = I.
///  - Its children attached at E_r = S_r + (length_r + l_r) R_r d_r; an Acclaim root's children
///    attach at S_0. So each child k gets t_k + (length_r + l_r) C_k^{-1} d_r as its tx ty tz
///    (they are added as dofs where it had none and this is not zero).
///  - Every other bone keeps its dofs and values.
/// The bones above r must form a chain (each with r's branch as its only child): a joint beside
/// that chain (a prop below the armature) cannot be kept, and is an InvalidArgument naming it.
#include "mocap/bvh_acclaim.hpp"

namespace lieshape::mocap {

/// The clip re-rooted at bone `root` (0: unchanged). Rotations are exact to ~1e-15 (the Euler
/// decomposition of axis_rotation.hpp), positions to rounding.
SkeletonMotion reroot(const Skeleton& skeleton, const Motion& motion, int root);

}  // namespace lieshape::mocap
