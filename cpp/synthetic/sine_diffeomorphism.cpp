#include "synthetic/sine_diffeomorphism.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/normal_sampler.hpp"
#include "core/portable_math.hpp"

namespace lieshape::synthetic {

namespace {

void check_x(double x, const char* what) {
  if (!(x >= 0.0 && x <= 1.0))
    throw InvalidArgument(std::string(what) + " evaluated at x = " + format_number(x) +
                          ", outside [0, 1]");
}
}  // namespace

SineDiffeomorphism::SineDiffeomorphism(const std::vector<double>& raw_weights, double epsilon)
    : raw_(raw_weights), epsilon_(epsilon) {
  if (raw_.empty()) throw InvalidArgument("a sine diffeomorphism needs at least one weight (M >= 1)");
  if (!(epsilon > 0.0 && epsilon < 1.0))
    throw InvalidArgument("diffeomorphism epsilon must lie in (0, 1), got " + std::to_string(epsilon));
  double l1 = 0.0;
  for (size_t n = 0; n < raw_.size(); ++n) {
    if (!std::isfinite(raw_[n]))
      throw InvalidArgument("diffeomorphism weight w_" + std::to_string(n + 1) + " is not finite");
    l1 += std::abs(raw_[n]);
  }
  if (!(l1 > 0.0)) throw InvalidArgument("diffeomorphism weights are all zero (||w||_1 = 0)");
  const double scale = (1.0 - epsilon) / l1;  // (3.40)
  a_.reserve(raw_.size());
  for (double w : raw_) a_.push_back(w * scale);
}

SineDiffeomorphism SineDiffeomorphism::random(std::uint64_t seed, const SineDiffeomorphismOptions& options) {
  if (options.basis_size < 1)
    throw InvalidArgument("diffeomorphism basis size M must be >= 1, got " +
                          std::to_string(options.basis_size));
  if (options.basis_size > 10000)
    throw ResourceLimit("diffeomorphism basis size M = " + std::to_string(options.basis_size) +
                        " is unreasonably large (limit 10000)");
  if (!(std::isfinite(options.weight_stddev) && options.weight_stddev > 0.0))
    throw InvalidArgument("diffeomorphism weight stddev must be finite and > 0, got " +
                          format_number(options.weight_stddev));
  NormalSampler normal(seed);
  std::vector<double> w(static_cast<size_t>(options.basis_size));
  for (auto& wn : w) wn = options.weight_stddev * normal.standard();
  return SineDiffeomorphism(w, options.epsilon);
}

double SineDiffeomorphism::operator()(double x) const {
  check_x(x, "diffeomorphism");
  double F = 0.0;
  for (size_t i = 0; i < a_.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    F += a_[i] * sin_cos_turns(0.5 * n * x).sin / (n * kPi);  // (3.35)-(3.36)
  }
  // phi maps [0, 1] onto itself; clamp so a last-ulp rounding can never leave the interval.
  return std::min(1.0, std::max(0.0, x + F));
}

double SineDiffeomorphism::derivative(double x) const {
  check_x(x, "diffeomorphism derivative");
  double dF = 0.0;
  for (size_t i = 0; i < a_.size(); ++i) {
    const double n = static_cast<double>(i + 1);
    dF += a_[i] * sin_cos_turns(0.5 * n * x).cos;  // (3.37)
  }
  return 1.0 + dF;  // (3.39)
}

VectorXd SineDiffeomorphism::operator()(const VectorXd& x) const {
  VectorXd y(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) y[i] = (*this)(x[i]);
  return y;
}

}  // namespace lieshape::synthetic
