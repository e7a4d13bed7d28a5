#include "lie/so3.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/user_text.hpp"

namespace lieshape::lie {

namespace {
// Below this angle the closed forms lose digits; two-term Taylor series are exact to ~1e-17.
constexpr double kSmallAngle = 1e-4;
}  // namespace

Matrix3 hat(const Vector3& w) {
  Matrix3 W;
  W << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return W;
}

Vector3 vee(const Matrix3& W) { return Vector3(W(2, 1), W(0, 2), W(1, 0)); }

Matrix3 so3_exp(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a, b;  // R = I + a*W + b*W^2  (2.23)
  if (theta < kSmallAngle) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + a * W + b * (W * W);
}

Vector3 so3_log(const Matrix3& R) {
  // (2.24) with the argument clamped; sin(theta)*axis from the skew part of R.
  const double cos_theta = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const Vector3 sin_axis = 0.5 * Vector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double sin_theta = sin_axis.norm();
  const double theta = std::atan2(sin_theta, cos_theta);

  if (cos_theta > -0.5) {
    // (2.25): w = theta / sin(theta) * vee((R - R^T)/2), series near 0.
    const double scale = theta < kSmallAngle ? 1.0 + theta * theta / 6.0 : theta / sin_theta;
    return scale * sin_axis;
  }
  // Near pi (2.25 is singular there): axis from the symmetric part,
  // R + R^T = 2 cos(theta) I + 2 (1 - cos(theta)) a a^T.
  const Matrix3 aaT =
      (0.5 * (R + R.transpose()) - cos_theta * Matrix3::Identity()) / (1.0 - cos_theta);
  Eigen::Index col = 0;
  aaT.diagonal().maxCoeff(&col);
  Vector3 axis = aaT.col(col) / std::sqrt(std::max(aaT(col, col), 1e-300));
  axis.normalize();
  if (axis.dot(sin_axis) < 0.0) axis = -axis;
  return theta * axis;
}

Matrix3 so3_left_jacobian(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a, b;  // (2.42): J = I + a*W + b*W^2
  if (theta < kSmallAngle) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + a * W + b * (W * W);
}

Matrix3 so3_left_jacobian_inverse(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  const double theta = std::sqrt(theta2);
  double b;  // (2.44): J^{-1} = I - W/2 + b*W^2, b = 1/theta^2 - (1+cos)/(2 theta sin)
  if (theta < kSmallAngle) {
    b = 1.0 / 12.0 + theta2 / 720.0;
  } else {
    // (1 + cos t) / sin t = cot(t/2): stable up to theta = pi and beyond.
    const double half = 0.5 * theta;
    b = 1.0 / theta2 - std::cos(half) / (2.0 * theta * std::sin(half));
  }
  const Matrix3 W = hat(w);
  return Matrix3::Identity() - 0.5 * W + b * (W * W);
}

double orthogonality_error(const Matrix3& R) {
  return (R.transpose() * R - Matrix3::Identity()).norm();
}

Matrix3 project_to_so3(const Matrix3& M) {
  if (!M.allFinite()) throw InvalidArgument("project to SO(3): the matrix has a non-finite entry");
  Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // The nearest rotation is unique when the two larger singular values are not both 0 and the
  // second is not 0 (rank >= 2); otherwise any of a family is as near, and none is "the" one.
  const Eigen::Vector3d sv = svd.singularValues();
  if (!(sv[1] > 1e-12 * sv[0]))
    throw InvalidArgument("project to SO(3): the matrix has rank " + std::string(sv[0] > 0.0 ? "1" : "0") +
                          " (singular values " + format_number(sv[0]) + ", " + format_number(sv[1]) + ", " +
                          format_number(sv[2]) + "), so no rotation is the nearest one");
  Matrix3 D = Matrix3::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace lieshape::lie
