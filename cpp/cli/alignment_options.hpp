#pragma once
/// \file alignment_options.hpp
/// The CLI flags shared by every subcommand that runs the DP (align, demo, distances ...).
#include <CLI/CLI.hpp>
#include <string>

#include "align/dp_alignment.hpp"
#include "core/error.hpp"

namespace lieshape::cli {

/// The core's options name their fields (AlignmentOptions::validate: "DP depth",
/// "resolution samples_per_second"); a user of the CLI typed flags. `e` with those names
/// rewritten as the flags (--depth, --samples-per-second).
InvalidArgument in_flag_names(const InvalidArgument& e);
std::string in_flag_names(std::string message);

/// A --samples-per-second value the resolution policy takes (align::ResolutionPolicy::validate),
/// checked by the option parser (exit status 2, as --threads -1).
CLI::Validator samples_per_second_check();

struct AlignmentFlags {
  int depth = 10;
  std::string energy = "squared";
  std::string normalization = "product";
  double rotation_weight = 1.0;
  double lambda = 0.0;
  bool thesis_quirks = false;
  bool exact = false;
  double samples_per_second = 120.0;
  int max_samples = 20000;
  double max_table_mib = 512.0;
  std::string distance = "warped";

  /// `preset_defaults`: the command has --preset, whose values the flags not given keep; the
  /// help then names them instead of this struct's defaults.
  void add_to(CLI::App& cmd, bool preset_defaults);
  /// The options of the flags, checked (AlignmentOptions::validate). An unknown name or a value
  /// out of range is a usage error (flag_checks.hpp usage_error: exit status 2).
  align::AlignmentOptions options() const;
  /// Sets in `o` (e.g. a preset's options) the values of the flags given on `cmd`'s command line.
  /// Then checks `o` (AlignmentOptions::validate); its errors name the flags and are usage errors.
  void override_given(const CLI::App& cmd, align::AlignmentOptions& o) const;

 private:
  align::AlignmentOptions options_in_core_names() const;
  void override_given_in_core_names(const CLI::App& cmd, align::AlignmentOptions& o) const;
};

}  // namespace lieshape::cli
