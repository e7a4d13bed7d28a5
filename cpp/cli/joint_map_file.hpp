#pragma once
/// \file joint_map_file.hpp
/// `--joint-map FILE`: a mapping file (mocap/joint_mapping.hpp) for the commands that build a
/// study's curves (distances, search, mean, modes, evaluate), applied to the skeletons that have a
/// joint it names (mocap::mapping_applies).
#include <CLI/CLI.hpp>
#include <string>

#include "mocap/joint_mapping.hpp"

namespace lieshape::cli {

/// Adds --joint-map to `cmd`, storing the path in `path` (an empty path is refused); `help`
/// replaces the study commands' description.
void add_joint_map_option(CLI::App& cmd, std::string& path, const std::string& help = "");

/// The mapping file at `path` parsed (errors name its line and field), or no overrides for "".
mocap::JointMapOverrides read_joint_map(const std::string& path);

}  // namespace lieshape::cli
