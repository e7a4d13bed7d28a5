#pragma once
/// \file flag_checks.hpp
/// CLI11 validators whose messages read like the CLI's others ("--threads: must be >= 0, got -1");
/// CLI11's own ranges print the double limits in full.
#include <CLI/CLI.hpp>
#include <climits>
#include <cmath>
#include <exception>
#include <functional>
#include <type_traits>
#include <string>
#include <vector>

#include "core/user_text.hpp"

namespace lieshape::cli {

/// Every flag whose value is out of range is refused by the option parser (exit status 2, before
/// any input is read), with a message naming the flag and the range: through these validators, or
/// usage_error for what only the combination of flags decides.
[[noreturn]] inline void usage_error(const std::string& message) { throw CLI::ValidationError(message); }

/// An integer flag from `min` to `max` (default: what an int holds), written in decimal digits
/// (with a '-'): CLI11 itself took '' as 0 (`--top ''`: "must be >= 1, got 0"), and '0x1' or ' 1'
/// as 1, and a number beyond an int failed with "Could not convert".
inline CLI::Validator at_least(long long min, long long max = INT_MAX) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        long long v = 0;
        const std::size_t digits = text.empty() || text[0] != '-' ? 0 : 1;
        if (text.size() == digits || text.find_first_not_of("0123456789", digits) != std::string::npos)
          return "'" + text + "' is not a whole number";
        if (!CLI::detail::lexical_cast(text, v) || v > max) return "must be <= " + std::to_string(max) + ", got " + text;
        return v < min ? "must be >= " + std::to_string(min) + ", got " + text : std::string();
      },
      "INT>=" + std::to_string(min));
}

/// A flag of type T (a number, or a name: std::string) whose range a core function decides
/// (`check` throws for a value out of it: a validate(), a parse_*): a number is parsed as at_least
/// does, and the core's message, with the core's names turned into flag names by `names` and
/// without a leading "<flag> ", is the validator's. The core's bounds and names are then written
/// once, where they are enforced.
template <class T>
CLI::Validator checked_by_core(std::function<void(T)> check, std::function<std::string(const std::string&)> names,
                               const std::string& flag) {
  return CLI::Validator(
      [check, names, flag](std::string& text) -> std::string {
        T v{};
        if constexpr (std::is_same_v<T, std::string>) {
          v = text;
        } else {
          if constexpr (std::is_integral_v<T>) {
            const std::string parsed = at_least(LLONG_MIN, INT_MAX)(text);
            if (!parsed.empty()) return parsed;
          }
          if (text.empty() || !CLI::detail::lexical_cast(text, v)) return "'" + text + "' is not a number";
        }
        try {
          check(v);
        } catch (const std::exception& e) {
          const std::string m = names(e.what());
          for (const std::string& prefix : {flag + ": ", flag + " "})
            if (m.rfind(prefix, 0) == 0) return m.substr(prefix.size());
          return m;
        }
        return {};
      },
      "");  // the help names the type alone ("INT", not "INT:INT")
}

/// A name flag that takes one of `names`: "must be one of text, json; got 'x'".
inline CLI::Validator one_of(std::vector<std::string> names) {
  std::string list, choices;
  for (const std::string& n : names) {
    list += (list.empty() ? "" : ", ") + n;
    choices += (choices.empty() ? "" : "|") + n;
  }
  return CLI::Validator(
      [names, list](std::string& text) -> std::string {
        for (const std::string& n : names)
          if (text == n) return {};
        return "must be one of " + list + "; got '" + escape(text, 80) + "'";
      },
      choices);
}

/// checked_by_core of a name (--preset, --method ...) whose parser's message needs no renaming.
inline CLI::Validator name_check(const std::string& flag, std::function<void(const std::string&)> parse) {
  return checked_by_core<std::string>([parse](std::string v) { parse(v); }, [](const std::string& m) { return m; },
                                      flag);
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
