#include "lie/product_group.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lieshape::lie {

GroupKind parse_group_kind(const std::string& name) {
  if (name == "so3" || name == "SO3" || name == "SO(3)") return GroupKind::SO3;
  if (name == "se3" || name == "SE3" || name == "SE(3)") return GroupKind::SE3;
  throw InvalidArgument("unknown group '" + name + "' (expected so3 or se3)");
}

std::string to_string(GroupKind kind) { return kind == GroupKind::SO3 ? "SO(3)" : "SE(3)"; }

std::string ProductGroup::name() const {
  return factors == 1 ? to_string(kind) : to_string(kind) + "^" + std::to_string(factors);
}

ProductElement::ProductElement(const ProductGroup& group)
    : group_(group),
      R_(static_cast<size_t>(group.factors), Matrix3::Identity()),
      t_(static_cast<size_t>(group.factors), Vector3::Zero()) {
  if (group.factors < 1) throw InvalidArgument("a product group needs at least 1 factor");
}

ProductElement ProductElement::operator*(const ProductElement& o) const {
  if (group_ != o.group_)
    throw DimensionMismatch("cannot compose elements of " + group_.name() + " and " +
                            o.group_.name());
  ProductElement out(group_);
  for (int i = 0; i < group_.factors; ++i) {
    out.R_[i] = R_[i] * o.R_[i];
    if (group_.kind == GroupKind::SE3) out.t_[i] = R_[i] * o.t_[i] + t_[i];
  }
  return out;
}

ProductElement ProductElement::inverse() const {
  ProductElement out(group_);
  for (int i = 0; i < group_.factors; ++i) {
    out.R_[i] = R_[i].transpose();
    if (group_.kind == GroupKind::SE3) out.t_[i] = -(out.R_[i] * t_[i]);
  }
  return out;
}

ProductElement ProductElement::exp(const ProductGroup& group,
                                   const Eigen::Ref<const Eigen::VectorXd>& xi) {
  if (xi.size() != group.dim())
    throw DimensionMismatch("exp on " + group.name() + " needs " + std::to_string(group.dim()) +
                            " coordinates, got " + std::to_string(xi.size()));
  ProductElement out(group);
  const int d = group.factor_dim();
  for (int i = 0; i < group.factors; ++i) {
    if (group.kind == GroupKind::SO3) {
      out.R_[i] = so3_exp(xi.segment<3>(d * i));
    } else {
      const SE3 g = se3_exp(xi.segment<6>(d * i));
      out.R_[i] = g.R;
      out.t_[i] = g.t;
    }
  }
  return out;
}

Eigen::VectorXd ProductElement::log() const {
  Eigen::VectorXd xi(group_.dim());
  const int d = group_.factor_dim();
  for (int i = 0; i < group_.factors; ++i) {
    if (group_.kind == GroupKind::SO3) {
      xi.segment<3>(d * i) = so3_log(R_[i]);
    } else {
      xi.segment<6>(d * i) = se3_log({R_[i], t_[i]});
    }
  }
  return xi;
}

std::string ProductElement::factor_problem(int i, double tolerance, double* orthogonality_error_out) const {
  const auto where = [i] { return "factor " + std::to_string(i); };
  if (!R_[i].allFinite()) return where() + ": rotation has a non-finite entry";
  if (!t_[i].allFinite()) return where() + ": translation has a non-finite entry";
  const double err = orthogonality_error(R_[i]);
  if (orthogonality_error_out) *orthogonality_error_out = err;
  if (!(err <= tolerance))
    return where() + ": rotation is not orthogonal (||R^T R - I|| = " + format_number(err) + ")";
  if (R_[i].determinant() <= 0.0) return where() + ": rotation has determinant <= 0 (a reflection)";
  return {};
}

std::string ProductElement::problem(double tolerance) const {
  for (int i = 0; i < group_.factors; ++i) {
    std::string p = factor_problem(i, tolerance);
    if (!p.empty()) return p;
  }
  return {};
}

void ProductElement::validate(const std::string& what, double tolerance) const {
  const std::string p = problem(tolerance);
  if (!p.empty()) throw InvalidArgument(what + ", " + p);
}

ProductElement geodesic_at(const ProductElement& a, const Eigen::VectorXd& xi, double t) {
  return ProductElement::exp(a.group(), t * xi) * a;
}

ProductElement geodesic(const ProductElement& a, const ProductElement& b, double t) {
  return geodesic_at(a, (b * a.inverse()).log(), t);
}

}  // namespace lieshape::lie
