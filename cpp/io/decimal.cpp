#include "io/decimal.hpp"

#include <cmath>
#include <string>

#include <fast_float/fast_float.h>

namespace lieshape::io {

namespace {
bool is_digit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

DecimalStatus parse_decimal(std::string_view token, double& out) {
  // Validate the shape first: no hex, nan, inf or locale-specific forms reach the conversion.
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
  // fast_float rounds correctly, as strtod does, with no locale and no long double: Emscripten's
  // strtod works in soft-float long double, and was 70 % of loading an AMC file in wasm.
  const char* first = token.data();
  if (*first == '+') ++first;  // from_chars, like C++17's, takes no '+'
  double v = 0.0;
  const fast_float::from_chars_result r = fast_float::from_chars(first, token.data() + n, v);
  if (r.ptr != token.data() + n) return DecimalStatus::NotANumber;
  // Beyond the double range fast_float gives +-inf; below it, the nearest double (a denormal or 0).
  if (!std::isfinite(v)) return DecimalStatus::NonFinite;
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
