#pragma once
/// \file text_tokens.hpp
/// Line and token scanning shared by the ASF, AMC and manifest parsers (internal to mocap/).
///
/// Lines come from io::TextLines (BOM, line endings, NUL, non-UTF-8 and trailing whitespace are
/// handled there, the same for every format). Tokens are separated by spaces, tabs, '\v', '\f'. A token starting with '#' begins a comment that runs to the
/// end of the line. Line numbers are 1-based. Numbers are parsed strictly in the "C" notation
/// ([+-]digits[.digits][e[+-]digits]); anything else (hex, "nan", "inf", trailing garbage) is not a
/// number, and a value that overflows a double is reported as non-finite.
#include <string>
#include <string_view>
#include <vector>

#include "io/text_lines.hpp"

namespace lieshape::mocap::text {

struct Line {
  int number = 0;                       ///< 1-based line number
  std::string_view raw;                 ///< the line without '\n' / '\r'
  std::vector<std::string_view> tokens; ///< whitespace-separated tokens before any comment
};

/// Iterates over the lines of a text, tokenising each; lines without tokens are still returned.
class LineScanner {
 public:
  /// Checks the text (io::TextLines); `file` names it in messages. Throws ParseError.
  LineScanner(std::string_view text, const std::string& file) : lines_(text, file) {}
  /// Reads the next line into `line`; false at the end of the text.
  bool next(Line& line);
  /// Reads the next line that has at least one token; false at the end of the text.
  bool next_nonblank(Line& line);
  /// Un-reads the line returned by the last next()/next_nonblank() (one level only).
  void push_back(const Line& line);
  /// 1-based number of the last line read (0 before the first).
  int line_number() const { return line_no_; }

 private:
  io::TextLines lines_;
  int line_no_ = 0;
  bool has_pushed_ = false;
  Line pushed_;
};

/// Splits `line` at whitespace, stopping at a token that starts with '#'.
std::vector<std::string_view> tokenize(std::string_view line);

/// Result of parsing a numeric token.
enum class NumberStatus { Ok, NotANumber, NonFinite };

/// Strict decimal parse of `token` (see file comment). With `allow_infinity`, the tokens
/// "inf", "+inf", "-inf" (any case) give +-infinity and status Ok (used for ASF limits).
NumberStatus parse_number(std::string_view token, double& out, bool allow_infinity = false);

/// Strict integer parse: optional sign and 1..18 digits. False on anything else.
bool parse_integer(std::string_view token, long long& out);

/// A short, escaped quotation of `token` for error messages (lieshape::quote, core/user_text.hpp).
std::string quote(std::string_view token);

/// ASCII lower-case copy.
std::string lower(std::string_view s);

}  // namespace lieshape::mocap::text
