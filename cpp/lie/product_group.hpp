#pragma once
/// \file product_group.hpp
/// Runtime-sized product groups G^n, G in {SO(3), SE(3)} (thesis 2.27-2.36, 2.46-2.54).
///
/// Conventions (tested in tests/cpp/test_product_group.cpp):
///  - Operations act factor by factor (2.31, 2.32, 2.49, 2.50).
///  - A tangent vector of G^n is the concatenation of the factors' vee coordinates, factor-major
///    (2.34, 2.52): SO(3)^n -> [w_1; ...; w_n] (3n numbers), SE(3)^n -> [w_1; v_1; ...; w_n; v_n].
#include <Eigen/Core>
#include <string>
#include <vector>

#include "lie/se3.hpp"
#include "lie/so3.hpp"

namespace lieshape::lie {

enum class GroupKind { SO3, SE3 };

/// Parses "so3"/"SO3"/"SO(3)" and "se3"/"SE3"/"SE(3)"; throws InvalidArgument otherwise.
GroupKind parse_group_kind(const std::string& name);
std::string to_string(GroupKind kind);

/// The group G^n: which factor group and how many factors.
struct ProductGroup {
  GroupKind kind = GroupKind::SO3;
  int factors = 1;

  /// Dimension of one factor's Lie algebra: 3 for SO(3), 6 for SE(3).
  int factor_dim() const { return kind == GroupKind::SO3 ? 3 : 6; }
  /// Dimension of the Lie algebra of G^n.
  int dim() const { return factors * factor_dim(); }
  /// e.g. "SO(3)^23".
  std::string name() const;
  bool operator==(const ProductGroup& o) const { return kind == o.kind && factors == o.factors; }
  bool operator!=(const ProductGroup& o) const { return !(*this == o); }
};

/// An element of G^n: one rotation per factor, plus one translation per factor for SE(3)
/// (the translations of an SO(3)^n element are kept at zero and ignored).
class ProductElement {
 public:
  /// The identity of G^n.
  explicit ProductElement(const ProductGroup& group);

  const ProductGroup& group() const { return group_; }
  const Matrix3& rotation(int factor) const { return R_[factor]; }
  Matrix3& rotation(int factor) { return R_[factor]; }
  const Vector3& translation(int factor) const { return t_[factor]; }
  Vector3& translation(int factor) { return t_[factor]; }
  /// Factor i as an SE(3) element (translation zero for SO(3)).
  SE3 factor(int i) const { return {R_[i], t_[i]}; }

  ProductElement operator*(const ProductElement& o) const;
  ProductElement inverse() const;

  /// exp: g^n -> G^n on the concatenated vee coordinates (2.31, 2.49).
  static ProductElement exp(const ProductGroup& group, const Eigen::Ref<const Eigen::VectorXd>& xi);
  /// log: G^n -> g^n (2.32, 2.50).
  Eigen::VectorXd log() const;

  /// Throws InvalidArgument naming `what` and the factor if an entry is not finite or a rotation
  /// is farther than `tolerance` from SO(3) (||R^T R - I||_F) or has det < 0.
  void validate(const std::string& what, double tolerance = 1e-6) const;
  /// The first problem validate() would report ("factor i: ..."), or "" if there is none.
  std::string problem(double tolerance = 1e-6) const;
  /// The problem of factor i alone, as problem() reports it. When its entries are finite,
  /// `*orthogonality_error` (if given) receives ||R_i^T R_i - I||_F.
  std::string factor_problem(int i, double tolerance, double* orthogonality_error = nullptr) const;

 private:
  ProductGroup group_;
  std::vector<Matrix3> R_;
  std::vector<Vector3> t_;
};

/// Geodesic interpolation zeta(t) = exp(t log(b a^{-1})) a, (2.19).
ProductElement geodesic(const ProductElement& a, const ProductElement& b, double t);
/// The same from xi = log(b a^{-1}), for many t on one geodesic: exp(t xi) a.
ProductElement geodesic_at(const ProductElement& a, const Eigen::VectorXd& xi, double t);

}  // namespace lieshape::lie
