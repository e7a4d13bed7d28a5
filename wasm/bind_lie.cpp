// Lie group helpers on single elements (thesis 2.4-2.5): exp/log of SO(3) and SE(3), projection
// onto SO(3). Matrices are row-major Float64Arrays; SE(3) elements are 12 numbers (R row-major, t).
#include <emscripten/bind.h>

#include <cmath>
#include <string>

#include "binding_support.hpp"
#include "core/user_text.hpp"
#include "lie/product_group.hpp"
#include "lie/se3.hpp"
#include "lie/so3.hpp"

namespace lieshape::wasm {
namespace {

lie::Matrix3 matrix3(const VectorXd& v, Eigen::Index offset = 0) {
  lie::Matrix3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = v[offset + 3 * i + j];
  return R;
}

// Elements and tangent vectors are checked here, so no NaN, no huge angle and no non-rotation comes
// back as a number: the core's exp/log assume valid input (hot paths validate curves once).
VectorXd fixed(const val& a, Eigen::Index n, const char* what) {
  VectorXd v = to_eigen(a, what);
  if (v.size() != n)
    throw DimensionMismatch(std::string(what) + " must have " + std::to_string(n) + " numbers, got " +
                            std::to_string(v.size()));
  for (Eigen::Index k = 0; k < n; ++k)
    if (!std::isfinite(v[k]))
      throw InvalidArgument(std::string(what) + "[" + std::to_string(k) + "] is " + format_number(v[k]) +
                            "; every entry must be a finite number");
  return v;
}

// |omega| beyond this has no meaningful rotation in double precision (the angle's fraction of 2 pi
// is lost): 2^52 * 2 pi would keep no digit; 1e6 keeps ten.
constexpr double kMaxAngle = 1e6;

void check_angle(const lie::Vector3& w, const char* what) {
  if (!(w.stableNorm() <= kMaxAngle))
    throw InvalidArgument(std::string(what) + " has angle |omega| = " + format_number(w.stableNorm()) +
                          ", too large to be meaningful (at most " + format_number(kMaxAngle) + " radians)");
}

// A rotation within the tolerance curves accept (ProductElement::problem's default).
lie::Matrix3 rotation(const VectorXd& v, const char* what) {
  const lie::Matrix3 R = matrix3(v);
  lie::ProductElement e(lie::ProductGroup{lie::GroupKind::SO3, 1});
  e.rotation(0) = R;
  const std::string p = e.problem();
  if (!p.empty())
    throw InvalidArgument(std::string(what) + " is not a rotation (" + p.substr(p.find(": ") + 2) +
                          "); projectToSO3 gives the nearest one");
  return R;
}

void put(const lie::Matrix3& R, double* out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = R(i, j);
}

val so3_exp(val w) {
  const VectorXd v = fixed(w, 3, "so3Exp: omega");
  check_angle(v.head<3>(), "so3Exp: omega");
  double out[9];
  put(lie::so3_exp(v.head<3>()), out);
  return to_float64_array(out, 9);
}

val so3_log(val r) {
  const lie::Vector3 w = lie::so3_log(rotation(fixed(r, 9, "so3Log: R"), "so3Log: R"));
  return to_float64_array(w.data(), 3);
}

val se3_exp(val xi) {
  const VectorXd v = fixed(xi, 6, "se3Exp: xi");
  check_angle(v.head<3>(), "se3Exp: xi's rotation part");
  const lie::SE3 g = lie::se3_exp(v.head<6>());
  double out[12];
  put(g.R, out);
  for (int i = 0; i < 3; ++i) out[9 + i] = g.t[i];
  return to_float64_array(out, 12);
}

val se3_log(val g) {
  const VectorXd v = fixed(g, 12, "se3Log: (R, t)");
  const lie::SE3 e{rotation(v, "se3Log: R"), v.segment<3>(9)};
  const lie::Vector6 xi = lie::se3_log(e);
  return to_float64_array(xi.data(), 6);
}

val project_to_so3(val m) {
  double out[9];
  put(lie::project_to_so3(matrix3(fixed(m, 9, "projectToSO3: M"))), out);
  return to_float64_array(out, 9);
}

}  // namespace

EMSCRIPTEN_BINDINGS(lieshape_lie) {
  emscripten::function("so3Exp", guarded<&so3_exp>);
  emscripten::function("so3Log", guarded<&so3_log>);
  emscripten::function("se3Exp", guarded<&se3_exp>);
  emscripten::function("se3Log", guarded<&se3_log>);
  emscripten::function("projectToSO3", guarded<&project_to_so3>);
}

}  // namespace lieshape::wasm
