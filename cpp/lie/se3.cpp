#include "lie/se3.hpp"

namespace lieshape::lie {

Matrix4 SE3::matrix() const {
  Matrix4 M = Matrix4::Identity();
  M.topLeftCorner<3, 3>() = R;
  M.topRightCorner<3, 1>() = t;
  return M;
}

Matrix4 se3_hat(const Vector6& xi) {
  Matrix4 X = Matrix4::Zero();
  X.topLeftCorner<3, 3>() = hat(xi.head<3>());
  X.topRightCorner<3, 1>() = xi.tail<3>();
  return X;
}

Vector6 se3_vee(const Matrix4& X) {
  Vector6 xi;
  xi << vee(X.topLeftCorner<3, 3>()), X.topRightCorner<3, 1>();
  return xi;
}

SE3 se3_exp(const Vector6& xi) {
  const Vector3 w = xi.head<3>();
  return {so3_exp(w), so3_left_jacobian(w) * xi.tail<3>()};
}

Vector6 se3_log(const SE3& g) {
  const Vector3 w = so3_log(g.R);
  Vector6 xi;
  xi << w, so3_left_jacobian_inverse(w) * g.t;
  return xi;
}

}  // namespace lieshape::lie
