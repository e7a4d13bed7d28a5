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
///  - heading_frame_curve: every increment seen from the heading frame g_k of its first sample
///    (a subsequence search's view, which cannot know where a window starts; below).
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

/// The curve with every increment seen from the root's heading frame at its first sample:
/// c'_0 = g_0^{-1} c_0 and c'_{k+1} c'_k^{-1} = g_k^{-1} (c_{k+1} c_k^{-1}) g_k, where g_k = Y(a_k)
/// for the root's heading a_k at sample k (SE(3)^n: the rigid motion (Y(a_k), h_k), h_k the root's
/// position with y = 0, acting on every factor, as in remove_heading; SO(3)^n: on the root factor
/// only). Its segment logarithms are Ad_{g_k^{-1}} xi_k (discrete_curve.hpp), so:
///  - a copy turned about the vertical (and moved, for poses) gives the same curve;
///  - turns made during the curve are kept (the vertical component of the root's xi_k is
///    unchanged; RemovePerFrame removes them);
///  - the curve of a window [s, e) of c and the window of this curve differ by a constant right
///    factor, which leaves every increment, the SRVT and geodesic interpolation (2.19) as they are,
///    so windows need not be known in advance (align/subsequence_search.hpp's `searched_as`);
///  - where the heading (and, for poses, the position) is constant, it is remove_heading(c, root,
///    RemoveInitial).
/// Throws as remove_heading for a bad root index.
curve::DiscreteCurve heading_frame_curve(const curve::DiscreteCurve& c, int root);

}  // namespace lieshape::mocap
