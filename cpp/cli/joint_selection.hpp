#pragma once
/// \file joint_selection.hpp
/// The --joints option of the commands that build motion curves (`distances`, `mean`, `modes`, `search`):
/// which joints the curves hold, on top of the preset's (study::StudyOptions::joints).
#include <CLI/CLI.hpp>
#include <string>

#include "study/motion_study.hpp"

namespace lieshape::cli {

/// Adds --joints (into `joints`) to `cmd`.
void add_joints_option(CLI::App& cmd, std::string& joints);

/// Applies a given --joints value to `o`: 'thesis' (its 21), 'all' (every joint of one shared
/// skeleton: o.joints empty), 'available' (the preset's joints every clip has, study::study_joints)
/// or comma-separated canonical names. Throws InvalidArgument for a list naming no joint.
void apply_joints_option(const std::string& joints, const std::string& preset, study::Method method,
                         study::StudyOptions& o);

}  // namespace lieshape::cli
