#pragma once
/// \file thesis_axes.hpp
/// The thesis's slots (motion_curve.hpp, thesis_rotation_curve) hold each joint's AMC angles M
/// alone, not its local rotation L = C M C^{-1} (forward_kinematics.hpp): M means the motion only
/// in the bone axes C of the ASF it was recorded with. The same motion under other axes C' has
/// M' = C'^{-1} C M C^{-1} C', a per-joint conjugation: a clip of 16_05 written back by `lieshape
/// convert` (every axis 0) was 4.40 from the original under the thesis preset, against 3.81 to
/// another jump (16_06). The thesis's code read CMU's files only, whose axes are one convention
/// (the ASFs of the 7 shared subjects agree to 1e-13 degrees), so that is what the preset takes.
#include <string>

#include "mocap/skeleton.hpp"

namespace lieshape::mocap {

/// How far (radians) a bone's axis rotation may be from CMU's before it is another convention:
/// 1e-3 (0.06 degrees), far above the axes' printing in CMU's files and far below any deliberate
/// change of convention.
inline constexpr double kThesisAxisTolerance = 1e-3;

/// Throws InvalidArgument unless every joint of thesis_joint_names() that the skeleton has (the
/// root by its `orientation`) has CMU's bone axis within kThesisAxisTolerance; the message names
/// the first joint that differs, both axes, and how many of the 21 differ.
void check_thesis_axes(const Skeleton& skeleton);

}  // namespace lieshape::mocap
