#include "io/decimal.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace lieshape::io {

namespace {
bool is_digit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

DecimalStatus parse_decimal(std::string_view token, double& out) {
  // Validate the shape first so strtod never sees hex, nan, inf or locale-specific forms.
  size_t i = 0;
  const size_t n = token.size();
  if (n == 0 || n > 64) return DecimalStatus::NotANumber;
  if (token[i] == '+' || token[i] == '-') ++i;
  size_t digits = 0;
  while (i < n && is_digit(token[i])) ++i, ++digits;
  if (i < n && token[i] == '.') {
    ++i;
    while (i < n && is_digit(token[i])) ++i, ++digits;
  }
  if (digits == 0) return DecimalStatus::NotANumber;
  if (i < n && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    if (i < n && (token[i] == '+' || token[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && is_digit(token[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return DecimalStatus::NotANumber;
  }
  if (i != n) return DecimalStatus::NotANumber;
  char buf[72];
  token.copy(buf, n);
  buf[n] = '\0';
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(buf, &end);
  if (end != buf + n) return DecimalStatus::NotANumber;
  if (!std::isfinite(v)) return DecimalStatus::NonFinite;
  // ERANGE with a finite result is underflow (a denormal or 0): accept the value.
  out = v;
  return DecimalStatus::Ok;
}

bool is_non_finite_word(std::string_view token) {
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) token.remove_prefix(1);
  std::string lower;
  for (char c : token) lower += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

}  // namespace lieshape::io
