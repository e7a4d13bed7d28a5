#pragma once
/// \file algebra_metric.hpp
/// Inner products on the Lie algebra of G^n (thesis 2.26, 2.35-2.36, 2.45, 2.53-2.54).
///
/// Convention: for a tangent vector with factor blocks (w_i) or (w_i, v_i),
///   ||xi||^2 = sum_i ( rotation_weight * |w_i|^2 + |v_i|^2 ).
///  - rotation_weight = 1: the Euclidean norm of the vee coordinates (2.26, right-hand side).
///  - rotation_weight = 2: the Frobenius norm of the matrix hat(xi) (2.26, 2.45, 2.54); this is
///    what the thesis's code used (per joint for motion capture, and 2*|w|^2 in its SE(3) DP).
///  - rotation_weight = 4: the literal factor 2 on the rotational difference in (3.27).
/// Everything downstream (SRVT, L2 distances, DP) works in *weighted coordinates*
/// xi_w = (sqrt(rotation_weight) w_i, v_i), in which this norm is the Euclidean one.
#include <Eigen/Core>

#include "core/types.hpp"
#include "lie/product_group.hpp"

namespace lieshape::lie {

struct AlgebraMetric {
  double rotation_weight = 1.0;

  static AlgebraMetric euclidean() { return {1.0}; }
  static AlgebraMetric frobenius() { return {2.0}; }

  /// Multiplies the rotational coordinates of each row of `xi` (a row = one tangent vector of
  /// `group`) by sqrt(rotation_weight), or divides when `inverse` is true.
  void apply(const ProductGroup& group, RowMatrix& rows, bool inverse = false) const;
  /// Throws InvalidArgument unless rotation_weight is in [1e-6, 1e6].
  void validate() const;
};

/// ||xi|| in the metric, for one tangent vector of `group`.
double algebra_norm(const ProductGroup& group, const Eigen::Ref<const Eigen::VectorXd>& xi,
                    const AlgebraMetric& metric);

}  // namespace lieshape::lie
