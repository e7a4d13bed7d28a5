#include "synthetic/velocity_fields.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace lieshape::synthetic {

namespace {
void check(int i, double t, const char* name) {
  if (i < 1 || i > 9)
    throw InvalidArgument(std::string(name) + "_i needs i in 1..9, got " + std::to_string(i));
  if (!std::isfinite(t)) throw InvalidArgument(std::string(name) + " evaluated at a non-finite t");
}
}  // namespace

Eigen::Vector3d omega(int i, double t) {
  check(i, t, "omega");
  using std::cos;
  using std::exp;
  using std::sin;
  switch (i) {  // (3.32)
    case 1: return {2 * sin(3 * t) * exp(t), 4 * cos(3 * t), 3 * t * sin(t) * cos(t)};
    case 2: return {3 * t, 4 * sin(10 * t), 3 * t * sin(t) * cos(t)};
    case 3: return {4 * t * t, 5 * sin(4 * t) * sin(6 * t), 3 * t * cos(t)};
    case 4: return {3 * sin(2 * t) * exp(-t), 5 * cos(2 * t), 4 * t * sin(t) * cos(t)};
    case 5: return {t * t * t, 5 * sin(5 * t), 2 * t * sin(t) * sin(t)};
    case 6: return {2 * t * t, 3 * sin(6 * t) * cos(t), 5 * t * cos(t) * cos(t)};
    case 7: return {-1.0, 6 * sin(3 * t), 3 * t * sin(t)};
    case 8: return {t * t, 4 * cos(3 * t), t * sin(t)};
    default: return {3 * t, 5 * sin(2 * t), 2 * t * cos(t)};
  }
}

Eigen::Vector3d v(int i, double t, V1Reading reading) {
  check(i, t, "v");
  using std::cos;
  using std::exp;
  using std::sin;
  switch (i) {  // (3.33)
    case 1:
      switch (reading) {
        case V1Reading::FirstThree: return {3 * t * sin(t) * cos(t), t, cos(t)};
        case V1Reading::DropFirst: return {t, cos(t), sin(3 * t)};
        case V1Reading::MergeTCos: return {3 * t * sin(t) * cos(t), t * cos(t), sin(3 * t)};
      }
      throw InvalidArgument("unknown V1Reading");
    case 2: return {sin(2 * t), cos(3 * t), exp(t)};
    case 3: return {cos(t) * cos(3 * t), sin(4 * t), cos(2 * t)};
    case 4: return {t * t, sin(t * t), exp(-t)};
    case 5:
      if (!(t > -1.0)) throw InvalidArgument("v_5 contains log(t + 1) and needs t > -1, got " + format_number(t));
      return {cos(2 * t), std::log(t + 1), t};
    case 6: return {sin(t) * cos(t), t * t * t, sin(t * t * t)};
    case 7: return {cos(5 * t), exp(t / 2), t * sin(t)};
    case 8: return {sin(2 * t), t * exp(-t), cos(t * t)};
    default: return {t * t * cos(t), sin(t * t), -0.5};
  }
}

void validate_shape_index(const lie::ProductGroup& group, int first) {
  if (group.factors < 1)
    throw InvalidArgument("group needs at least one factor, got " + std::to_string(group.factors));
  if (first < 1 || first + group.factors - 1 > 9)
    throw InvalidArgument("shape index " + std::to_string(first) + " is invalid for " + group.name() +
                          ": needs 1 <= first and first + " + std::to_string(group.factors) +
                          " - 1 <= 9 (omega_i, v_i exist for i = 1..9)");
}

Eigen::VectorXd shape_velocity(const lie::ProductGroup& group, int first, double t, V1Reading reading) {
  validate_shape_index(group, first);
  const int d = group.factor_dim();
  Eigen::VectorXd u(group.dim());
  for (int f = 0; f < group.factors; ++f) {  // (3.41)
    u.segment<3>(d * f) = omega(first + f, t);
    if (group.kind == lie::GroupKind::SE3) u.segment<3>(d * f + 3) = v(first + f, t, reading);
  }
  return u;
}

}  // namespace lieshape::synthetic
