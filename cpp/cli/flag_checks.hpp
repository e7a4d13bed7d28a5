#pragma once
/// \file flag_checks.hpp
/// CLI11 validators whose messages read like the CLI's others ("--threads: must be >= 0, got -1");
/// CLI11's own ranges print the double limits in full.
#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <string>

#include "core/user_text.hpp"

namespace lieshape::cli {

/// An integer flag of at least `min`, written in decimal digits (with a '-'): CLI11 itself took
/// '' as 0 (`--top ''`: "must be >= 1, got 0"), and '0x1' or ' 1' as 1.
inline CLI::Validator at_least(long long min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        long long v = 0;
        const std::size_t digits = text.empty() || text[0] != '-' ? 0 : 1;
        if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos ||
            !CLI::detail::lexical_cast(text, v))
          return "'" + text + "' is not a whole number";
        return v < min ? "must be >= " + std::to_string(min) + ", got " + text : std::string();
      },
      "INT>=" + std::to_string(min));
}

/// A number flag that is finite and above `min` (or at least `min` when `inclusive`): "nan", "inf"
/// and 1e999 are refused as well.
inline CLI::Validator finite_above(double min, bool inclusive) {
  const std::string bound = std::string(inclusive ? ">= " : "> ") + format_number(min);
  return CLI::Validator(
      [min, inclusive, bound](std::string& text) -> std::string {
        double v = 0.0;
        const std::string message = "must be a finite number " + bound + ", got " + text;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v)) return message;
        return (inclusive ? v >= min : v > min) ? std::string() : message;
      },
      "NUMBER" + bound);
}

/// An unsigned 64-bit flag (a seed, a count): CLI11 would wrap -1 to 2^64 - 1 and clamp a larger
/// number to it, both in silence.
inline CLI::Validator unsigned_64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string message = "must be a whole number from 0 to 18446744073709551615, got " + text;
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return message;
        try {
          std::size_t used = 0;
          (void)std::stoull(text, &used);
          return used == text.size() ? std::string() : message;
        } catch (const std::exception&) {
          return message;
        }
      },
      "UINT64");
}

}  // namespace lieshape::cli
