#include "cli/joint_map_file.hpp"

#include "cli/file_io.hpp"

namespace lieshape::cli {

void add_joint_map_option(CLI::App& cmd, std::string& path, const std::string& help) {
  cmd.add_option("--joint-map", path,
                 help.empty() ? "mapping file for other skeletons: lines 'canonical<TAB>joint name' (see `lieshape "
                                "joints`), applied to the skeletons that have a joint it names"
                              : help)
      ->check(CLI::Validator(
          [](std::string& v) { return v.empty() ? std::string("needs the mapping file's path, got ''") : std::string(); },
          "PATH"));
}

mocap::JointMapOverrides read_joint_map(const std::string& path) {
  return path.empty() ? mocap::JointMapOverrides{} : mocap::parse_joint_map(read_file(path), path);
}

}  // namespace lieshape::cli
