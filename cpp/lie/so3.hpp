#pragma once
/// \file so3.hpp
/// The rotation group SO(3) and its Lie algebra so(3) (thesis 2.4).
///
/// Conventions (tested in tests/cpp/test_so3.cpp):
///  - Rotations are 3x3 matrices acting on column vectors; composition is the matrix product.
///  - hat/vee follow (2.21)/(2.22): hat(w) = [[0,-w3,w2],[w3,0,-w1],[-w2,w1,0]].
///  - exp is Rodrigues' formula (2.23); log inverts it (2.24, 2.25) with the rotation angle
///    in [0, pi]. At theta = pi the axis sign is arbitrary; log(R) is then any of the two.
///  - Near theta = 0 and theta = pi log is evaluated by series / the symmetric part of R, so it
///    stays accurate to ~1e-15 (2.25 itself is singular at pi); the arccos argument is clamped.
#include <Eigen/Core>
#include <Eigen/LU>

namespace lieshape::lie {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

/// hat: R^3 -> so(3), (2.21).
Matrix3 hat(const Vector3& w);
/// vee: so(3) -> R^3, (2.22). Reads the skew part (entries (2,1), (0,2), (1,0)).
Vector3 vee(const Matrix3& W);

/// exp: so(3) -> SO(3) on vee coordinates, Rodrigues (2.23).
Matrix3 so3_exp(const Vector3& w);
/// log: SO(3) -> so(3) on vee coordinates, (2.24)-(2.25); |result| in [0, pi].
Vector3 so3_log(const Matrix3& R);

/// Left Jacobian J_l(w) of SO(3), (2.42).
Matrix3 so3_left_jacobian(const Vector3& w);
/// Inverse left Jacobian J_l^{-1}(w), (2.44). Finite for |w| < 2*pi.
Matrix3 so3_left_jacobian_inverse(const Vector3& w);

/// ||R^T R - I||_F: distance of a 3x3 matrix from the orthogonal group (drift measure).
double orthogonality_error(const Matrix3& R);

/// Nearest rotation (polar factor via SVD, det forced to +1).
Matrix3 project_to_so3(const Matrix3& M);

}  // namespace lieshape::lie
