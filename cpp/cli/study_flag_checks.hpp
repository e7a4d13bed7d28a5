#pragma once
/// \file study_flag_checks.hpp
/// The validators (flag_checks.hpp name_check) of the motion-study names the subcommands take:
/// an unknown one is a usage error (exit status 2) before any input is read.
#include <CLI/CLI.hpp>
#include <string>

#include "batch/pair_partition.hpp"
#include "cli/flag_checks.hpp"
#include "mocap/heading.hpp"
#include "study/motion_study.hpp"

namespace lieshape::cli {

inline CLI::Validator preset_check() {
  return name_check("--preset", [](const std::string& v) { (void)study::preset(v, study::Method::Dp); });
}
inline CLI::Validator method_check() {
  return name_check("--method", [](const std::string& v) { (void)study::parse_method(v); });
}
inline CLI::Validator curves_check() {
  return name_check("--curves", [](const std::string& v) { (void)study::parse_curve_kind(v); });
}
inline CLI::Validator heading_check() {
  return name_check("--heading", [](const std::string& v) { (void)mocap::parse_heading(v); });
}
inline CLI::Validator shard_check() {
  return name_check("--shard", [](const std::string& v) { (void)batch::parse_shard(v); });
}

}  // namespace lieshape::cli
