#pragma once
/// \file mirror.hpp
/// Left-right mirror of motion curves: the motion a subject would make if left and right were
/// swapped. It needs the joint correspondence (lfemur <-> rfemur, ...) and the reflection of
/// every rotation.
///
/// Conventions (tested in tests/cpp/test_mirror_invariance.cpp):
///  - The mirror is the reflection P of the skeleton's rest frame across the plane between its
///    left and right sides: P = diag(-1, 1, 1) when the sides lie apart along X (CMU skeletons:
///    the left side along +X, lhumerus points to +x, Y up; most BVH files), diag(1, 1, -1) along Z.
///    `mirror_axis` finds it from the rest pose; Y is the vertical (heading.hpp), so a skeleton
///    whose sides lie apart along Y, or along no axis, is refused rather than mirrored wrongly.
///    Left/right bones have mirrored axes (C_r = P C_l P, e.g. CMU's lfemur axis 0 0 20, rfemur
///    0 0 -20; BVH rest frames are the identity).
///  - Joint correspondence on the canonical (CMU ASF) joint names of the study's curves
///    (mocap/joint_mapping.hpp maps other skeletons onto them): l/r + hipjoint, femur, tibia, foot,
///    toes, clavicle, humerus, radius, wrist, hand, fingers, thumb pair up (lfemur <-> rfemur);
///    every other joint (root, lowerback, thorax, head, ...) is its own partner.
///  - Factor i of the mirrored curve is P X_p P for a rotation factor (X_p = factor of the
///    partner joint p), and (P R_p P, P t_p) for an SE(3) factor. For local rotations
///    L = C M C^{-1} with symmetric axes, P L_r P is the local rotation of the left joint whose
///    AMC angles are those of the right one with ry and rz negated (P Rx(a) P = Rx(a),
///    P Ry(a) P = Ry(-a), P Rz(a) P = Rz(-a)); the same holds for the AMC angles M themselves,
///    so the thesis's slot curves are mirrored by the same formula.
#include <string>
#include <vector>

#include "curve/discrete_curve.hpp"
#include "mocap/joint_mapping.hpp"
#include "mocap/motion.hpp"
#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// The mirror partner of canonical joint `name` (see the file comment).
std::string mirror_joint_name(const std::string& name);

/// partner[i] = index into `joints` of the mirror partner of joints[i]. Throws InvalidArgument
/// when a partner is not among `joints` (e.g. lfemur without rfemur). An empty name (an identity
/// slot) is its own partner.
std::vector<int> mirror_partners(const std::vector<std::string>& joints);

/// The axis (0 = X, 2 = Z) along which the skeleton's left and right sides lie apart in the clip's
/// rest pose (forward_kinematics.hpp: rotations 0, translations as in `motion`'s first frame, where
/// a BVH joint's offset lives): the dominant axis of E_l - E_r over the mapped lateral pairs
/// (femur, hipjoint, humerus, ...; E = where the bone ends). Throws InvalidArgument naming `file`
/// when no pair is mapped, or the dominant axis is Y or under 80 % of the offset's length.
int mirror_axis(const Skeleton& skeleton, const Motion& motion, const JointMapping& mapping, const std::string& file);

/// The mirrored curve (file comment). `partners` has one entry per factor (mirror_partners);
/// `axis` is mirror_axis's (0: CMU's X).
curve::DiscreteCurve mirror_curve(const curve::DiscreteCurve& c, const std::vector<int>& partners, int axis = 0);

}  // namespace lieshape::mocap
