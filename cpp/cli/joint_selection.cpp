#include "cli/joint_selection.hpp"

#include <sstream>

#include "cli/flag_checks.hpp"
#include "core/error.hpp"
#include "mocap/motion_curve.hpp"

namespace lieshape::cli {

void add_joints_option(CLI::App& cmd, std::string& joints) {
  cmd.add_option("--joints", joints,
                 "joints of rotation/pose curves: comma-separated canonical (CMU ASF) names, 'thesis' (its 21), "
                 "'available' (the preset's joints that every clip has) or 'all' (every joint of one shared skeleton)")
      ->check(name_check("--joints", [](const std::string& v) {
        study::StudyOptions o;
        apply_joints_option(v, "default", study::Method::Dp, o);
      }));
}

void apply_joints_option(const std::string& joints, const std::string& preset, study::Method method,
                         study::StudyOptions& o) {
  o.joints.clear();
  if (joints == "thesis") {
    o.joints = mocap::thesis_joint_names();
  } else if (joints == "all") {
    // every rotating joint of the clips' one shared skeleton
  } else if (joints == "available") {
    o.joints = study::preset(preset, method).joints;
    o.joints_available = true;
  } else {
    std::stringstream ss(joints);
    for (std::string j; std::getline(ss, j, ',');)
      if (!j.empty()) o.joints.push_back(j);
    // An empty list would mean "every joint" below (o.joints empty), not what was typed.
    if (o.joints.empty())
      throw InvalidArgument("--joints '" + joints +
                            "' names no joint: give comma-separated joint names, 'thesis', 'available' or 'all'");
  }
}

}  // namespace lieshape::cli
