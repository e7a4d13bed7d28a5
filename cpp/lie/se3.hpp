#pragma once
/// \file se3.hpp
/// The rigid-motion group SE(3) (thesis 2.5).
///
/// Conventions (tested in tests/cpp/test_se3.cpp):
///  - An element is (R, t), the 4x4 matrix [[R, t], [0, 1]]; composition is the matrix product:
///    (R1,t1)(R2,t2) = (R1 R2, R1 t2 + t1).
///  - Tangent vectors are 6-vectors ordered (omega, v): rotation first, (2.39)-(2.40).
///  - exp(omega, v) = (exp(omega^), J_l(omega) v), (2.41); log inverts it with J_l^{-1}, (2.43).
#include <Eigen/Core>

#include "lie/so3.hpp"

namespace lieshape::lie {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix4 = Eigen::Matrix4d;

struct SE3 {
  Matrix3 R = Matrix3::Identity();
  Vector3 t = Vector3::Zero();

  static SE3 identity() { return {}; }
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.t + t}; }
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
  Matrix4 matrix() const;
};

/// hat: R^6 -> se(3), (2.39).
Matrix4 se3_hat(const Vector6& xi);
/// vee: se(3) -> R^6, (2.40).
Vector6 se3_vee(const Matrix4& X);
/// exp: se(3) -> SE(3), (2.41)-(2.42).
SE3 se3_exp(const Vector6& xi);
/// log: SE(3) -> se(3), (2.43)-(2.44).
Vector6 se3_log(const SE3& g);

}  // namespace lieshape::lie
