#include "mocap/text_tokens.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/user_text.hpp"
#include "io/decimal.hpp"

namespace lieshape::mocap::text {

namespace {
bool is_space(char c) { return io::is_blank(c) || c == '\r'; }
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
  io::TextLine raw;
  if (!lines_.next(raw)) return false;
  line_no_ = raw.number;
  line.number = raw.number;
  line.raw = raw.text;
  line.tokens = tokenize(raw.text);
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
  switch (io::parse_decimal(token, out)) {
    case io::DecimalStatus::Ok: return NumberStatus::Ok;
    case io::DecimalStatus::NonFinite: return NumberStatus::NonFinite;
    default: return NumberStatus::NotANumber;
  }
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

std::string quote(std::string_view token) { return lieshape::quote(token); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace lieshape::mocap::text
