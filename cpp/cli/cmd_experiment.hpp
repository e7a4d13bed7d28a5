#pragma once
/// \file cmd_experiment.hpp
/// `lieshape experiment <name>`: a subcommand group. Each experiment registers itself from its
/// own cmd_experiment_<name>.cpp, the same way top-level commands do (command_registry.hpp):
///   static const lieshape::cli::RegisterExperiment reg([](CLI::App& experiment) {
///     CLI::App* cmd = experiment.add_subcommand("chapter4", "...");
///     ...
///   });
#include "cli/command_registry.hpp"

namespace lieshape::cli {

inline std::vector<CommandSetup>& experiment_setups() {
  static std::vector<CommandSetup> setups;
  return setups;
}

struct RegisterExperiment {
  explicit RegisterExperiment(CommandSetup setup) { experiment_setups().push_back(std::move(setup)); }
};

}  // namespace lieshape::cli
