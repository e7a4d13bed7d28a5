#pragma once
/// \file error.hpp
/// Typed exceptions of lieshape. Every error message names the problem and, where there is one,
/// the offending index, file, line or field. The wasm bindings turn these into JS `Error`s.
#include <stdexcept>
#include <string>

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
/// "file:line: field: message".
class ParseError : public Error {
 public:
  ParseError(std::string file, int line, std::string field, const std::string& message)
      : Error(format(file, line, field, message)),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field,
                            const std::string& message) {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
    if (!field.empty()) out += field + ": ";
    return out + message;
  }
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace lieshape
