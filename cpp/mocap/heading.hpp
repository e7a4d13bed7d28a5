#pragma once
/// \file heading.hpp
/// Global heading: the rotation of a whole recording about the vertical axis (which way the
/// subject faces and walks). Two clips that differ only by a heading should compare equal.
///
/// Conventions (tested in tests/cpp/test_heading_invariance.cpp):
///  - Vertical axis = +Y, the CMU global frame (forward_kinematics.hpp). yaw_rotation(a) =
///    rotation_about(Y, a).
///  - heading_angle(R) is the yaw Y(a) closest to R, i.e. the a maximising trace(Y(a)^T R):
///    a = atan2(R02 - R20, R00 + R22). It satisfies heading_angle(Y(b) R) = heading_angle(R) + b
///    (mod 2 pi) exactly, for any R (it is 0 in the degenerate case R00 + R22 = R02 - R20 = 0, a
///    root turned upside down).
///  - Heading::RemoveInitial: every frame's root orientation R_t (and, for pose curves, every
///    world pose, with the root's horizontal position) is expressed in the frame of the root's
///    heading and horizontal position at the first frame of the range: Y(a_0)^T R_t. This removes
///    a constant heading exactly and keeps the turns made during the clip.
///  - Heading::RemovePerFrame: Y(a_t)^T R_t at every frame t: the root keeps only its tilt and roll
///    relative to where it faces (turning while walking is removed too).
#include <string>

#include "curve/discrete_curve.hpp"
#include "mocap/axis_rotation.hpp"

namespace lieshape::mocap {

enum class Heading { Keep, RemoveInitial, RemovePerFrame };

/// "keep" | "initial" | "per-frame"; throws InvalidArgument otherwise.
Heading parse_heading(const std::string& name);
std::string to_string(Heading heading);

/// The rotation about the vertical axis (+Y) by `angle` radians.
Matrix3 yaw_rotation(double angle);

/// The heading (yaw) of R, see the file comment.
double heading_angle(const Matrix3& R);

/// The curve with its heading removed (file comment). Factor `root` holds the root's world
/// orientation. SO(3)^n: only that factor changes, R -> Y^T R. SE(3)^n (world poses): every factor
/// (R, S) -> (Y^T R, Y^T (S - h)), h = the root factor's position with y = 0. Throws
/// InvalidArgument for a root index outside the factors.
curve::DiscreteCurve remove_heading(const curve::DiscreteCurve& c, int root, Heading heading);

}  // namespace lieshape::mocap
