#pragma once
/// \file axis_rotation.hpp
/// Rotations about the coordinate axes and their composition in the Acclaim convention.
///
/// Conventions (stated once here; tested in tests/cpp/test_forward_kinematics.cpp):
///  - Rotations act on column vectors; angles in radians, right-handed (counter-clockwise when
///    looking down the axis towards the origin): rotation_about(Z, a) maps (1,0,0) to
///    (cos a, sin a, 0).
///  - An order string / dof list names rotations in the order they are APPLIED to a vector:
///    "XYZ" with angles (ax, ay, az) is R = Rz(az) * Ry(ay) * Rx(ax) — each later axis is
///    multiplied on the left. This is the Acclaim meaning of an ASF `axis ... XYZ` and of a dof
///    list "rx ry rz", and what CMU's mocapPlayer computes for both (its rotationZ*rotationY*
///    rotationX for the axis, glRotate z, y, x for the AMC angles).
#include <Eigen/Core>
#include <string>
#include <string_view>

namespace lieshape::mocap {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

enum class Axis { X = 0, Y = 1, Z = 2 };

/// The largest angle the motion readers (AMC, BVH) accept, in degrees: 1e9, about 2.8 million
/// turns. Unwrapped angles of a long recording stay far below it; a larger one is damage (at 1e15
/// degrees a double no longer resolves one degree, and 1e300 is no angle at all).
inline constexpr double kMaxFileAngleDegrees = 1e9;

/// The elementary rotation about `axis` by `angle` radians.
Matrix3 rotation_about(Axis axis, double angle);

/// A permutation of the three axes, in application order (see file comment).
struct AxisOrder {
  Axis first = Axis::X, second = Axis::Y, third = Axis::Z;
  /// Parses "XYZ", "zyx", ... (a permutation of X, Y, Z, any case); returns false otherwise.
  static bool parse(std::string_view text, AxisOrder& out);
  std::string to_string() const;
};

/// R = R_third(angles[third]) * R_second(angles[second]) * R_first(angles[first]), where
/// `angles` holds the angle about X, Y, Z (in that fixed slot order, radians).
Matrix3 compose_axis_rotations(const AxisOrder& order, const Vector3& angles);

/// The inverse of compose_axis_rotations: angles (about X, Y, Z, radians) with
/// compose_axis_rotations(order, angles) == R for a rotation matrix R. The middle rotation's
/// angle lies in [-pi/2, pi/2], the others in (-pi, pi]; at gimbal lock (middle angle +-pi/2)
/// the first applied angle is 0. Recomposition error ~1e-15 (tests/cpp/test_bvh.cpp).
Vector3 decompose_axis_rotations(const AxisOrder& order, const Matrix3& R);

}  // namespace lieshape::mocap
