#include "core/user_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lieshape {

std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

namespace {

void append_hex(std::string& out, unsigned char c) {
  static const char digits[] = "0123456789ABCDEF";
  out += "\\x";
  out += digits[c >> 4];
  out += digits[c & 15];
}

}  // namespace

std::string escape(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0, i = 0;
  while (i < text.size()) {
    if (chars == max_chars) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      append_hex(out, c);
      ++i;
    } else if (n > 1) {
      // U+0080..U+009F are C1 control characters: escape them too.
      if (c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0) {
        append_hex(out, c);
        append_hex(out, static_cast<unsigned char>(text[i + 1]));
      } else {
        out.append(text.substr(i, n));
      }
      i += n;
    } else {
      switch (c) {
        case '\t': out += "\\t"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\0': out += "\\0"; break;
        case '\\': out += "\\\\"; break;
        default:
          if (c < 0x20 || c == 0x7F) append_hex(out, c);
          else out += static_cast<char>(c);
      }
      ++i;
    }
    ++chars;
  }
  return out;
}

std::string quote(std::string_view text, std::size_t max_chars) {
  return "'" + escape(text, max_chars) + "'";
}

namespace {

// Characters (code points) of valid UTF-8 text, as escape counts them.
std::size_t utf8_chars(std::string_view s) {
  std::size_t n = 0;
  for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

}  // namespace

std::string quote_path(std::string_view path, std::size_t max_chars) {
  const std::string whole = escape(path, path.size());
  if (utf8_chars(whole) <= max_chars) return "'" + whole + "'";
  const std::size_t slash = path.find_last_of("/\\");
  if (slash == std::string_view::npos) return quote(path, max_chars);
  const std::string folder = escape(path.substr(0, slash + 1), path.size());
  const std::string name = escape(path.substr(slash + 1), path.size());
  // The last folders that fit in what is left (at least the separator before the file name),
  // whole ones only, counted in characters (a UTF-8 sequence is one).
  const std::size_t name_chars = utf8_chars(name);
  const std::size_t room = max_chars > name_chars + 4 ? max_chars - name_chars - 3 : 1;
  // A separator is '/' or '\\' (escaped as two backslashes: either counts).
  const auto separator = [&](std::size_t i) { return folder[i] == '/' || folder[i] == '\\'; };
  std::size_t start = folder.size(), kept = 0;
  while (start > 0 && kept < room) {
    --start;
    if ((static_cast<unsigned char>(folder[start]) & 0xC0) != 0x80) ++kept;
  }
  while (start > 0 && start < folder.size() && !separator(start) && !separator(start - 1)) ++start;
  return "'..." + folder.substr(start) + name + "'";
}

std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  if (value == 0) return std::signbit(value) ? "-0" : "0";
  char buf[40];
  if (value == std::floor(value) && std::fabs(value) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  // Tidy the exponent the way people write it: 1e+308 -> 1e308, 1e-07 -> 1e-7.
  std::string s(buf);
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  bool negative = false;
  std::size_t k = 0;
  if (k < exponent.size() && (exponent[k] == '+' || exponent[k] == '-')) negative = exponent[k++] == '-';
  while (k + 1 < exponent.size() && exponent[k] == '0') ++k;
  return mantissa + "e" + (negative ? "-" : "") + exponent.substr(k);
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 5) {
    bytes /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return buf;
}

}  // namespace lieshape
