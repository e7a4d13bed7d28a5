#pragma once
/// \file flag_checks.hpp
/// CLI11 validators whose messages read like the CLI's others ("--threads: must be >= 0, got -1");
/// CLI11's own ranges print the double limits in full.
#include <CLI/CLI.hpp>
#include <string>

namespace lieshape::cli {

/// An integer flag of at least `min`.
inline CLI::Validator at_least(long long min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        long long v = 0;
        if (!CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a whole number";
        return v < min ? "must be >= " + std::to_string(min) + ", got " + text : std::string();
      },
      "INT>=" + std::to_string(min));
}

}  // namespace lieshape::cli
