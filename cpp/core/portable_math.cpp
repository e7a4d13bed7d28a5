#include "core/portable_math.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace lieshape {

namespace {

// fdlibm's split of ln 2: kLn2Hi has 32 trailing zero bits, so e * kLn2Hi is exact for |e| < 2^20.
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kSqrtHalf = 0.70710678118654752440;
constexpr double kHalfPi = 1.57079632679489661923;

// 1 / (2k+1)! and 1 / (2k)! for k = 0..11, folded at compile time by correctly rounded divisions.
struct TaylorCoefficients {
  double sin[12];
  double cos[12];
};
constexpr TaylorCoefficients make_coefficients() {
  TaylorCoefficients c{};
  double inv_fact = 1.0;  // 1/n!
  for (int n = 0; n <= 23; ++n) {
    if (n > 0) inv_fact = inv_fact / n;
    const double signed_value = ((n / 2) % 2 == 0) ? inv_fact : -inv_fact;
    if (n % 2 == 0) c.cos[n / 2] = signed_value;
    else c.sin[n / 2] = signed_value;
  }
  return c;
}
constexpr TaylorCoefficients kTaylor = make_coefficients();

}  // namespace

double portable_log(double x) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw InvalidArgument("portable_log needs a finite positive argument, got " + format_number(x));
  int e = 0;
  double m = std::frexp(x, &e);  // exact: x = m 2^e, m in [0.5, 1)
  if (m < kSqrtHalf) {
    m *= 2.0;
    e -= 1;
  }
  const double z = (m - 1.0) / (m + 1.0);
  const double w = z * z;
  double p = 1.0 / 25.0;
  for (int k = 11; k >= 1; --k) p = p * w + 1.0 / (2 * k + 1);
  p = p * w + 1.0;
  const double log_m = 2.0 * z * p;
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + log_m);
}

SinCos sin_cos_turns(double u) {
  if (!std::isfinite(u) || std::abs(u) >= 4503599627370496.0)
    throw InvalidArgument("sin_cos_turns needs a finite argument below 2^52 in magnitude, got " +
                          format_number(u));
  double t = u - std::floor(u);  // exact, in [0, 1] (1 only by rounding of tiny negatives)
  if (t >= 1.0) t = 0.0;
  const double t4 = 4.0 * t;  // exact
  const double qd = std::floor(t4);
  const int q = static_cast<int>(qd);
  const double f = t4 - qd;  // exact, in [0, 1)
  const double a = f * kHalfPi;
  const double a2 = a * a;
  double s = kTaylor.sin[11];
  double c = kTaylor.cos[11];
  for (int k = 10; k >= 0; --k) {
    s = s * a2 + kTaylor.sin[k];
    c = c * a2 + kTaylor.cos[k];
  }
  s *= a;
  switch (q) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

}  // namespace lieshape
