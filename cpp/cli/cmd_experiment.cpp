// `lieshape experiment`: the group of reproducible thesis experiments (chapter3, ...). The group
// itself only hosts the experiments registered through cmd_experiment.hpp.
#include "cli/cmd_experiment.hpp"

namespace {

const lieshape::cli::RegisterCommand reg([](CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("experiment", "run a thesis experiment and write its tables");
  cmd->require_subcommand(1);
  for (const auto& setup : lieshape::cli::experiment_setups()) setup(*cmd);
});

}  // namespace
