#pragma once
/// \file error.hpp
/// Typed exceptions of lieshape and the one message format of the project:
///
///     FILE:LINE: FIELD: problem (what was expected)
///
/// FILE and LINE are left out when there is none (LINE 0 = not tied to a line); FIELD names the
/// column, keyword, option or clip. Everything taken from the input (file names, tokens) is
/// escaped (core/user_text.hpp) so control bytes, NUL and non-UTF-8 bytes never reach a terminal
/// or a page raw, and numbers are printed with format_number. Messages use the user's words
/// (file, line, column, option, clip), never internal function names. The wasm bindings turn these
/// into JS `LieshapeError`s with the same text.
#include <stdexcept>
#include <string>

#include "core/user_text.hpp"

namespace lieshape {

/// Base class of every error lieshape throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A function argument is out of its domain (wrong size, NaN, non-increasing grid, depth < 1 ...).
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& what) : Error(what) {}
};

/// Two inputs do not fit together (different groups, factor counts, dimensions ...).
class DimensionMismatch : public Error {
 public:
  explicit DimensionMismatch(const std::string& what) : Error(what) {}
};

/// A request that would need more memory or time than is reasonable (e.g. d^L too large).
class ResourceLimit : public Error {
 public:
  explicit ResourceLimit(const std::string& what) : Error(what) {}
};

/// Malformed text input. Carries file, 1-based line and field; what() reads
/// "file:line: field: problem" or, with `expected`, "file:line: field: problem (expected)".
class ParseError : public Error {
 public:
  ParseError(std::string file, int line, std::string field, const std::string& problem)
      : Error(format(file, line, field, problem)),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)) {}
  ParseError(std::string file, int line, std::string field, const std::string& problem,
             const std::string& expected)
      : ParseError(std::move(file), line, std::move(field), problem + " (" + expected + ")") {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

  /// "FILE:LINE: " (escaped; "<input>" for an unnamed text), the prefix of every located message.
  static std::string location(const std::string& file, int line) {
    std::string out = file.empty() ? std::string("<input>") : escape(file, 200);
    if (line > 0) out += ":" + std::to_string(line);
    return out + ": ";
  }

 private:
  static std::string format(const std::string& file, int line, const std::string& field,
                            const std::string& problem) {
    std::string out = location(file, line);
    if (!field.empty()) out += escape(field, 80) + ": ";
    return out + problem;
  }
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace lieshape
