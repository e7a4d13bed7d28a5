#include "mocap/text_tokens.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace lieshape::mocap::text {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

std::vector<std::string_view> tokenize(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size() || line[i] == '#') break;
    size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

bool LineScanner::next(Line& line) {
  if (has_pushed_) {
    has_pushed_ = false;
    line = pushed_;
    line_no_ = line.number;
    return true;
  }
  if (pos_ >= text_.size()) return false;
  size_t eol = text_.find('\n', pos_);
  if (eol == std::string_view::npos) eol = text_.size();
  std::string_view raw = text_.substr(pos_, eol - pos_);
  pos_ = eol + 1;
  if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
  ++line_no_;
  line.number = line_no_;
  line.raw = raw;
  line.tokens = tokenize(raw);
  return true;
}

bool LineScanner::next_nonblank(Line& line) {
  while (next(line))
    if (!line.tokens.empty()) return true;
  return false;
}

void LineScanner::push_back(const Line& line) {
  pushed_ = line;
  has_pushed_ = true;
}

NumberStatus parse_number(std::string_view token, double& out, bool allow_infinity) {
  if (allow_infinity) {
    const std::string t = lower(token);
    if (t == "inf" || t == "+inf" || t == "infinity" || t == "+infinity") {
      out = std::numeric_limits<double>::infinity();
      return NumberStatus::Ok;
    }
    if (t == "-inf" || t == "-infinity") {
      out = -std::numeric_limits<double>::infinity();
      return NumberStatus::Ok;
    }
  }
  // Validate the shape first so strtod never sees hex, nan, inf or locale-specific forms.
  size_t i = 0;
  const size_t n = token.size();
  if (n == 0 || n > 64) return NumberStatus::NotANumber;
  if (token[i] == '+' || token[i] == '-') ++i;
  size_t digits = 0;
  while (i < n && is_digit(token[i])) ++i, ++digits;
  if (i < n && token[i] == '.') {
    ++i;
    while (i < n && is_digit(token[i])) ++i, ++digits;
  }
  if (digits == 0) return NumberStatus::NotANumber;
  if (i < n && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    if (i < n && (token[i] == '+' || token[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && is_digit(token[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return NumberStatus::NotANumber;
  }
  if (i != n) return NumberStatus::NotANumber;
  char buf[72];
  token.copy(buf, n);
  buf[n] = '\0';
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(buf, &end);
  if (end != buf + n) return NumberStatus::NotANumber;
  if (!std::isfinite(v)) return NumberStatus::NonFinite;
  // ERANGE with a finite result is underflow (a denormal or 0): accept the value.
  out = v;
  return NumberStatus::Ok;
}

bool parse_integer(std::string_view token, long long& out) {
  size_t i = 0;
  bool negative = false;
  if (!token.empty() && (token[0] == '+' || token[0] == '-')) {
    negative = token[0] == '-';
    i = 1;
  }
  if (i == token.size() || token.size() - i > 18) return false;
  long long v = 0;
  for (; i < token.size(); ++i) {
    if (!is_digit(token[i])) return false;
    v = v * 10 + (token[i] - '0');
  }
  out = negative ? -v : v;
  return true;
}

std::string quote(std::string_view token) {
  std::string out = "'";
  const size_t n = token.size() < 40 ? token.size() : 40;
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (token.size() > 40) out += "...";
  return out + "'";
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace lieshape::mocap::text
