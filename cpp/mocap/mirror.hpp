#pragma once
/// \file mirror.hpp
/// Left-right mirror of motion curves: the motion a subject would make if left and right were
/// swapped. It needs the joint correspondence (lfemur <-> rfemur, ...) and the reflection of
/// every rotation.
///
/// Conventions (tested in tests/cpp/test_mirror_invariance.cpp):
///  - The mirror is the reflection P = diag(-1, 1, 1) of the skeleton's rest frame: CMU skeletons
///    have their left side along +X (lhumerus points to +x), Y up, and left/right bones with
///    mirrored axes (C_r = P C_l P, e.g. lfemur axis 0 0 20, rfemur 0 0 -20).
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

namespace lieshape::mocap {

/// The mirror partner of canonical joint `name` (see the file comment).
std::string mirror_joint_name(const std::string& name);

/// partner[i] = index into `joints` of the mirror partner of joints[i]. Throws InvalidArgument
/// when a partner is not among `joints` (e.g. lfemur without rfemur). An empty name (an identity
/// slot) is its own partner.
std::vector<int> mirror_partners(const std::vector<std::string>& joints);

/// The mirrored curve (file comment). `partners` has one entry per factor (mirror_partners).
curve::DiscreteCurve mirror_curve(const curve::DiscreteCurve& c, const std::vector<int>& partners);

}  // namespace lieshape::mocap
